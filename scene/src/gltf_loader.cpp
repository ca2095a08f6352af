// gltf_loader.cpp: tinygltf -> Scene (see gltf_loader.h).
//
// Debian's libtinygltf-dev ships tiny_gltf.h together with a compiled libtinygltf.so (linked
// as TinyGLTF::TinyGLTF), so no translation unit here defines TINYGLTF_IMPLEMENTATION; the
// library's stb_image decoder is replaced by OpenImageIO through SetImageLoader.
#include "bvhsim/scene/gltf_loader.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <tiny_gltf.h>

#include "gltf_image_loader.h"
#include "gltf_internal.h"
#include "gltf_schema.h"

namespace bvhsim::scene {

namespace {

/// tinygltf reports several lines; the CLI contract is one line (docs/cli.md).
std::string one_line(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' '))
        text.pop_back();
    for (char& c : text)
        if (c == '\n' || c == '\r') c = ';';
    return text.empty() ? "tinygltf could not parse the file" : text;
}

/// A GLB file starts with the magic "glTF" (glTF 2.0 spec §4.4.2).
bool is_binary_gltf(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error("cannot open the file");
    char magic[4] = {};
    in.read(magic, 4);
    return in.gcount() == 4 && magic[0] == 'g' && magic[1] == 'l' && magic[2] == 'T' &&
           magic[3] == 'F';
}

tinygltf::Model parse(const std::filesystem::path& file, ImageLoadContext& images) {
    tinygltf::TinyGLTF parser;
    images.base_dir = file.parent_path();
    parser.SetImageLoader(&load_image_with_oiio, &images);
    tinygltf::Model model;
    std::string error, warning;
    const bool binary = is_binary_gltf(file);
    const bool ok = binary ? parser.LoadBinaryFromFile(&model, &error, &warning, file.string())
                           : parser.LoadASCIIFromFile(&model, &error, &warning, file.string());
    if (!ok) throw std::runtime_error(one_line(error));
    gltf::check_json_types(file, binary);  // what tinygltf parsed leniently
    return model;
}

Scene convert(const tinygltf::Model& model, const std::string& name, const ImageLoadContext& images,
              const gltf::Warn& warn) {
    Scene scene;
    scene.name = name;
    const std::vector<gltf::NodeInstance> nodes = gltf::flatten_scene_nodes(model);
    const std::uint32_t default_material =
        gltf::convert_materials(model, scene, images.first_problem, warn);
    for (const gltf::NodeInstance& instance : nodes) {
        const int mesh = model.nodes[instance.node].mesh;
        if (mesh < 0) continue;
        if (static_cast<std::size_t>(mesh) >= model.meshes.size())
            throw std::runtime_error("node " + std::to_string(instance.node) + " refers to mesh " +
                                     std::to_string(mesh) + " which does not exist");
        const auto& primitives = model.meshes[mesh].primitives;
        for (std::size_t p = 0; p < primitives.size(); ++p)
            gltf::append_primitive(
                model, primitives[p], instance.world, default_material, scene,
                "mesh " + std::to_string(mesh) + " primitive " + std::to_string(p), warn);
    }
    if (scene.triangles.empty()) throw std::runtime_error("the scene has no triangles");
    scene.file_cameras = gltf::find_cameras(model, nodes, warn);
    scene.lights = gltf::find_lights(model, nodes, warn);
    scene.camera = scene.file_cameras.empty() ? framing_camera(scene_bounds(scene))
                                              : scene.file_cameras.front();
    check_scene(scene);
    return scene;
}

}  // namespace

Scene load_gltf(const std::filesystem::path& file, const GltfLoadOptions& options) {
    const std::string file_name = file.string();
    const gltf::Warn warn = options.warn ? options.warn : [&](const std::string& message) {
        std::fprintf(stderr, "bvhsim: warning: %s: %s\n", file_name.c_str(), message.c_str());
    };
    try {
        ImageLoadContext images;
        const tinygltf::Model model = parse(file, images);
        return convert(model, file.stem().string(), images, warn);
    } catch (const std::bad_alloc&) {
        throw std::runtime_error(file_name + ": out of memory (sizes in the file too large?)");
    } catch (const std::exception& error) {
        throw std::runtime_error(file_name + ": " + one_line(error.what()));
    }
}

}  // namespace bvhsim::scene
