// gltf_schema.cpp: see gltf_schema.h.
#include "gltf_schema.h"

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace bvhsim::scene::gltf {

namespace {

using nlohmann::json;

enum class Kind { kObject, kArray, kString, kNumber, kIndex, kBoolean };

[[noreturn]] void wrong(const std::string& path, const char* expected) {
    throw std::runtime_error("wrong type: " + path + " must be " + expected);
}

bool is_kind(const json& value, Kind kind) {
    switch (kind) {
        case Kind::kObject:
            return value.is_object();
        case Kind::kArray:
            return value.is_array();
        case Kind::kString:
            return value.is_string();
        case Kind::kNumber:
            return value.is_number();
        case Kind::kIndex:
            return value.is_number_unsigned() ||
                   (value.is_number_integer() && value.get<long long>() >= 0);
        case Kind::kBoolean:
            return value.is_boolean();
    }
    return false;
}

const char* kind_name(Kind kind) {
    switch (kind) {
        case Kind::kObject:
            return "an object";
        case Kind::kArray:
            return "an array";
        case Kind::kString:
            return "a string";
        case Kind::kNumber:
            return "a number";
        case Kind::kIndex:
            return "a non-negative integer";
        case Kind::kBoolean:
            return "a boolean";
    }
    return "?";
}

/// The generic rules (spec §5: glTFProperty, glTFChildOfRootProperty) plus the listed
/// properties' kinds, for one object.
void check_object(const json& object, const std::string& path,
                  std::initializer_list<std::pair<const char*, Kind>> properties) {
    if (!object.is_object()) wrong(path, "an object");
    if (const auto name = object.find("name"); name != object.end() && !name->is_string())
        wrong(path + ".name", "a string");
    if (const auto extensions = object.find("extensions"); extensions != object.end()) {
        if (!extensions->is_object()) wrong(path + ".extensions", "an object");
        for (const auto& [key, value] : extensions->items())
            if (!value.is_object()) wrong(path + ".extensions." + key, "an object");
    }
    for (const auto& [key, kind] : properties)
        if (const auto value = object.find(key); value != object.end() && !is_kind(*value, kind))
            wrong(path + "." + key, kind_name(kind));
}

void check_array_of(const json& array, const std::string& path, Kind kind) {
    if (!array.is_array()) wrong(path, "an array");
    for (std::size_t i = 0; i < array.size(); ++i)
        if (!is_kind(array[i], kind)) wrong(path + "[" + std::to_string(i) + "]", kind_name(kind));
}

template <typename Check>
void for_each_in(const json& root, const char* key, Check&& check) {
    const auto array = root.find(key);
    if (array == root.end()) return;
    if (!array->is_array()) wrong(key, "an array");
    for (std::size_t i = 0; i < array->size(); ++i)
        check((*array)[i], std::string(key) + "[" + std::to_string(i) + "]");
}

/// The object of extension `name` on `object`, or null (check_object checked its kind).
const json* extension(const json& object, const char* name) {
    const auto extensions = object.find("extensions");
    if (extensions == object.end() || !extensions->is_object()) return nullptr;
    const auto found = extensions->find(name);
    return found == extensions->end() ? nullptr : &*found;
}

/// KHR_lights_punctual README, light.schema.json: type (required), color (3 numbers),
/// intensity, range (> 0 when present) and, for a spot light, its cone angles.
void check_light(const json& light, const std::string& path) {
    check_object(light, path,
                 {{"type", Kind::kString},
                  {"color", Kind::kArray},
                  {"intensity", Kind::kNumber},
                  {"range", Kind::kNumber},
                  {"spot", Kind::kObject}});
    if (!light.contains("type")) wrong(path + ".type", "present (required)");
    if (light.contains("color")) check_array_of(light["color"], path + ".color", Kind::kNumber);
    if (light.contains("range") && !(light["range"].get<double>() > 0.0))
        wrong(path + ".range", "a number > 0");
    if (light.contains("spot"))
        check_object(light["spot"], path + ".spot",
                     {{"innerConeAngle", Kind::kNumber}, {"outerConeAngle", Kind::kNumber}});
}

void check_lights_extension(const json& root) {
    const json* lights = extension(root, "KHR_lights_punctual");
    if (!lights) return;
    const std::string path = "extensions.KHR_lights_punctual";
    check_object(*lights, path, {{"lights", Kind::kArray}});
    if (lights->contains("lights"))
        for_each_in(*lights, "lights", [&](const json& light, const std::string& where) {
            check_light(light, path + "." + where);
        });
}

void check_texture_info(const json& material, const char* key, const std::string& path) {
    const auto info = material.find(key);
    if (info == material.end()) return;
    check_object(*info, path + "." + key,
                 {{"index", Kind::kIndex},
                  {"texCoord", Kind::kIndex},
                  {"scale", Kind::kNumber},
                  {"strength", Kind::kNumber}});
}

void check_material(const json& material, const std::string& path) {
    check_object(material, path,
                 {{"pbrMetallicRoughness", Kind::kObject},
                  {"emissiveFactor", Kind::kArray},
                  {"alphaMode", Kind::kString},
                  {"alphaCutoff", Kind::kNumber},
                  {"doubleSided", Kind::kBoolean}});
    if (const auto pbr = material.find("pbrMetallicRoughness"); pbr != material.end()) {
        check_object(*pbr, path + ".pbrMetallicRoughness",
                     {{"baseColorFactor", Kind::kArray},
                      {"metallicFactor", Kind::kNumber},
                      {"roughnessFactor", Kind::kNumber}});
        if (pbr->contains("baseColorFactor"))
            check_array_of((*pbr)["baseColorFactor"],
                           path + ".pbrMetallicRoughness.baseColorFactor", Kind::kNumber);
        check_texture_info(*pbr, "baseColorTexture", path + ".pbrMetallicRoughness");
        check_texture_info(*pbr, "metallicRoughnessTexture", path + ".pbrMetallicRoughness");
    }
    if (material.contains("emissiveFactor"))
        check_array_of(material["emissiveFactor"], path + ".emissiveFactor", Kind::kNumber);
    for (const char* key : {"normalTexture", "occlusionTexture", "emissiveTexture"})
        check_texture_info(material, key, path);
    if (const json* strength = extension(material, "KHR_materials_emissive_strength"))
        check_object(*strength, path + ".extensions.KHR_materials_emissive_strength",
                     {{"emissiveStrength", Kind::kNumber}});
}

void check_mesh(const json& mesh, const std::string& path) {
    check_object(mesh, path, {{"primitives", Kind::kArray}, {"weights", Kind::kArray}});
    if (!mesh.contains("primitives")) wrong(path + ".primitives", "present (required)");
    const json& primitives = mesh["primitives"];
    for (std::size_t p = 0; p < primitives.size(); ++p) {
        const std::string where = path + ".primitives[" + std::to_string(p) + "]";
        check_object(primitives[p], where,
                     {{"attributes", Kind::kObject},
                      {"indices", Kind::kIndex},
                      {"material", Kind::kIndex},
                      {"mode", Kind::kIndex},
                      {"targets", Kind::kArray}});
        if (primitives[p].contains("attributes"))
            for (const auto& [name, accessor] : primitives[p]["attributes"].items())
                if (!is_kind(accessor, Kind::kIndex))
                    wrong(where + ".attributes." + name, "an accessor index");
    }
}

void check_node(const json& node, const std::string& path) {
    check_object(node, path,
                 {{"children", Kind::kArray},
                  {"mesh", Kind::kIndex},
                  {"camera", Kind::kIndex},
                  {"skin", Kind::kIndex},
                  {"matrix", Kind::kArray},
                  {"translation", Kind::kArray},
                  {"rotation", Kind::kArray},
                  {"scale", Kind::kArray},
                  {"weights", Kind::kArray}});
    if (node.contains("children"))
        check_array_of(node["children"], path + ".children", Kind::kIndex);
    if (const json* light = extension(node, "KHR_lights_punctual")) {
        check_object(*light, path + ".extensions.KHR_lights_punctual", {{"light", Kind::kIndex}});
        if (!light->contains("light"))
            wrong(path + ".extensions.KHR_lights_punctual.light", "present (required)");
    }
    for (const char* key : {"matrix", "translation", "rotation", "scale"})
        if (node.contains(key)) check_array_of(node[key], path + "." + key, Kind::kNumber);
}

void check_document(const json& root) {
    check_object(root, "the document",
                 {{"asset", Kind::kObject},
                  {"scene", Kind::kIndex},
                  {"extensionsUsed", Kind::kArray},
                  {"extensionsRequired", Kind::kArray}});
    for_each_in(root, "scenes", [](const json& scene, const std::string& path) {
        check_object(scene, path, {{"nodes", Kind::kArray}});
        if (scene.contains("nodes")) check_array_of(scene["nodes"], path + ".nodes", Kind::kIndex);
    });
    check_lights_extension(root);
    for_each_in(root, "nodes", check_node);
    for_each_in(root, "meshes", check_mesh);
    for_each_in(root, "materials", check_material);
    for_each_in(root, "accessors", [](const json& accessor, const std::string& path) {
        check_object(accessor, path,
                     {{"bufferView", Kind::kIndex},
                      {"byteOffset", Kind::kIndex},
                      {"componentType", Kind::kIndex},
                      {"normalized", Kind::kBoolean},
                      {"count", Kind::kIndex},
                      {"type", Kind::kString},
                      {"min", Kind::kArray},
                      {"max", Kind::kArray},
                      {"sparse", Kind::kObject}});
    });
    for_each_in(root, "bufferViews", [](const json& view, const std::string& path) {
        check_object(view, path,
                     {{"buffer", Kind::kIndex},
                      {"byteOffset", Kind::kIndex},
                      {"byteLength", Kind::kIndex},
                      {"byteStride", Kind::kIndex},
                      {"target", Kind::kIndex}});
    });
    for_each_in(root, "buffers", [](const json& buffer, const std::string& path) {
        check_object(buffer, path, {{"uri", Kind::kString}, {"byteLength", Kind::kIndex}});
    });
    for_each_in(root, "images", [](const json& image, const std::string& path) {
        check_object(
            image, path,
            {{"uri", Kind::kString}, {"mimeType", Kind::kString}, {"bufferView", Kind::kIndex}});
    });
    for_each_in(root, "textures", [](const json& texture, const std::string& path) {
        check_object(texture, path, {{"sampler", Kind::kIndex}, {"source", Kind::kIndex}});
    });
    for_each_in(root, "cameras", [](const json& camera, const std::string& path) {
        check_object(camera, path,
                     {{"type", Kind::kString},
                      {"perspective", Kind::kObject},
                      {"orthographic", Kind::kObject}});
        if (camera.contains("perspective"))
            check_object(camera["perspective"], path + ".perspective",
                         {{"yfov", Kind::kNumber},
                          {"znear", Kind::kNumber},
                          {"zfar", Kind::kNumber},
                          {"aspectRatio", Kind::kNumber}});
    });
}

/// The JSON chunk of a GLB file (spec §4.4.3): 12-byte header, then chunk 0 = JSON.
std::string glb_json_chunk(const std::string& bytes) {
    if (bytes.size() < 20) throw std::runtime_error("GLB file shorter than its headers");
    std::uint32_t length = 0, type = 0;
    std::memcpy(&length, bytes.data() + 12, 4);
    std::memcpy(&type, bytes.data() + 16, 4);
    if (type != 0x4E4F534Au || length > bytes.size() - 20)
        throw std::runtime_error("GLB file without a valid JSON chunk");
    return bytes.substr(20, length);
}

}  // namespace

void check_json_types(const std::filesystem::path& file, bool binary) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = binary ? glb_json_chunk(buffer.str()) : buffer.str();
    const json root = json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (root.is_discarded()) throw std::runtime_error("the JSON does not parse");
    check_document(root);
}

}  // namespace bvhsim::scene::gltf
