// scene_source.cpp: see scene_source.h.
#include "bvhsim/scene/scene_source.h"

#include <filesystem>
#include <stdexcept>
#include <string>

#include "bvhsim/scene/builtin_scenes.h"
#include "bvhsim/scene/gltf_loader.h"

namespace bvhsim::scene {

Scene load_scene(std::string_view name_or_path) {
    if (const BuiltinScene* builtin = find_builtin_scene(name_or_path)) {
        Scene scene = builtin->generate();
        check_scene(scene);
        return scene;
    }
    const std::filesystem::path path{std::string(name_or_path)};
    const std::string extension = path.extension().string();
    std::error_code error;
    if ((extension == ".gltf" || extension == ".glb") &&
        std::filesystem::is_regular_file(path, error))
        return load_gltf(path);
    std::string names;
    for (const BuiltinScene& scene : builtin_scenes())
        names += (names.empty() ? "" : ", ") + std::string(scene.name);
    throw std::invalid_argument("unknown scene '" + std::string(name_or_path) +
                                "' (built-in: " + names + "; or an existing .gltf/.glb file)");
}

}  // namespace bvhsim::scene
