// gltf_materials.cpp: glTF metallic-roughness materials (spec §3.9.2) and their textures.
#include <cmath>
#include <stdexcept>
#include <string>

#include <tiny_gltf.h>

#include "gltf_internal.h"

namespace bvhsim::scene::gltf {

namespace {

/// Scene::textures holds one entry per glTF image; a material's glTF texture index maps to
/// its image (texture.source). -1 when absent or not decoded.
int texture_image(const tinygltf::Model& model, const Scene& scene, int texture_index,
                  const std::string& material, int& fallbacks) {
    if (texture_index < 0) return -1;
    if (static_cast<std::size_t>(texture_index) >= model.textures.size())
        throw std::runtime_error("material '" + material + "' refers to texture " +
                                 std::to_string(texture_index) + " which does not exist");
    const int source = model.textures[texture_index].source;
    if (source < 0 || static_cast<std::size_t>(source) >= model.images.size())
        throw std::runtime_error("texture " + std::to_string(texture_index) + " refers to image " +
                                 std::to_string(source) + " which does not exist");
    if (scene.textures[source].empty()) {
        ++fallbacks;
        return -1;
    }
    return source;
}

Texture convert_image(const tinygltf::Image& image) {
    Texture texture;
    texture.name = image.name.empty() ? image.uri.substr(0, 64) : image.name;
    // Our image loader always yields 8-bit RGBA; anything else is left empty.
    const std::size_t expected = static_cast<std::size_t>(std::max(image.width, 0)) *
                                 static_cast<std::size_t>(std::max(image.height, 0)) * 4;
    if (image.component == 4 && image.bits == 8 && expected > 0 && image.image.size() == expected) {
        texture.width = image.width;
        texture.height = image.height;
        texture.rgba8 = image.image;
    }
    return texture;
}

float finite_or(double value, float fallback) {
    return std::isfinite(value) ? static_cast<float>(value) : fallback;
}

/// One line for every texture that fell back to its factor (not one per use).
void warn_fallbacks(const tinygltf::Model& model, const Scene& scene, int fallbacks,
                    const std::string& image_problem, const Warn& warn) {
    int undecoded = 0;
    std::string first_missing;
    for (std::size_t i = 0; i < scene.textures.size(); ++i) {
        if (!scene.textures[i].empty()) continue;
        if (undecoded++ == 0 && !model.images[i].uri.empty())
            first_missing = "image " + std::to_string(i) + " '" +
                            model.images[i].uri.substr(0, 80) + "' is missing or empty";
    }
    if (fallbacks == 0) return;
    const std::string why = image_problem.empty() ? first_missing : image_problem;
    warn(std::to_string(undecoded) + " of " + std::to_string(scene.textures.size()) +
         " images could not be decoded (first: " + (why.empty() ? "no data" : why) + "); " +
         std::to_string(fallbacks) + " material texture(s) use their factors instead");
}

}  // namespace

std::uint32_t convert_materials(const tinygltf::Model& model, Scene& scene,
                                const std::string& image_problem, const Warn& warn) {
    int fallbacks = 0;
    scene.textures.clear();
    for (const tinygltf::Image& image : model.images)
        scene.textures.push_back(convert_image(image));
    for (const tinygltf::Material& source : model.materials) {
        Material material;
        material.name = source.name;
        const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
        if (pbr.baseColorFactor.size() == 4)
            for (int c = 0; c < 4; ++c)
                material.base_color_factor[c] = finite_or(pbr.baseColorFactor[c], 1.0f);
        material.metallic = finite_or(pbr.metallicFactor, 1.0f);
        material.roughness = finite_or(pbr.roughnessFactor, 1.0f);
        if (source.emissiveFactor.size() == 3)
            for (int c = 0; c < 3; ++c)
                material.emissive_factor[c] =
                    std::max(finite_or(source.emissiveFactor[c], 0.0f), 0.0f);
        // KHR_materials_emissive_strength README: emitted radiance = factor x texture x strength.
        material.emissive_factor *=
            emissive_strength(source, "material " + std::to_string(scene.materials.size()) + " '" +
                                          source.name + "'");
        material.base_color_texture =
            texture_image(model, scene, pbr.baseColorTexture.index, source.name, fallbacks);
        material.emissive_texture =
            texture_image(model, scene, source.emissiveTexture.index, source.name, fallbacks);
        scene.materials.push_back(material);
    }
    // Spec §3.9.6: a primitive without a material uses the default one (white, metallic 1,
    // roughness 1).
    warn_fallbacks(model, scene, fallbacks, image_problem, warn);
    Material default_material;
    default_material.name = "glTF default";
    scene.materials.push_back(default_material);
    return static_cast<std::uint32_t>(scene.materials.size() - 1);
}

}  // namespace bvhsim::scene::gltf
