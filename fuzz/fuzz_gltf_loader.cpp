// libFuzzer target: the glTF loader on arbitrary .glb and .gltf bytes. Every input must load a
// scene that passes check_scene, or fail with a one-line std::exception; never crash or hang.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "bvhsim/scene/gltf_loader.h"
#include "bvhsim/scene/scene.h"

// libFuzzer's entry point keeps its own name.
extern "C" int LLVMFuzzerTestOneInput(  // NOLINT(readability-identifier-naming)
    const uint8_t* data, size_t size) {
    // The first byte chooses the container: binary .glb or JSON .gltf.
    const bool binary = size > 0 && (data[0] & 1);
    // TMPDIR decides where (the CTest replay points it into the build tree); the file is
    // removed after each input so that no run leaves it behind.
    static const std::string stem =
        (std::filesystem::temp_directory_path() / ("bvhsim_fuzz_gltf_" + std::to_string(getpid())))
            .string();
    const std::string path = stem + (binary ? ".glb" : ".gltf");
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file) return 0;
    if (size > 1) std::fwrite(data + 1, 1, size - 1, file);
    std::fclose(file);
    try {
        bvhsim::scene::GltfLoadOptions options;
        options.warn = [](const std::string&) {};
        const bvhsim::scene::Scene scene = bvhsim::scene::load_gltf(path, options);
        bvhsim::scene::check_scene(scene);
    } catch (const std::exception&) {
    }
    std::remove(path.c_str());
    return 0;
}
