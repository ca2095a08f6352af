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

enum class Kind { Object, Array, String, Number, Index, Boolean };

[[noreturn]] void wrong(const std::string& path, const char* expected) {
    throw std::runtime_error("wrong type: " + path + " must be " + expected);
}

bool is_kind(const json& value, Kind kind) {
    switch (kind) {
        case Kind::Object:
            return value.is_object();
        case Kind::Array:
            return value.is_array();
        case Kind::String:
            return value.is_string();
        case Kind::Number:
            return value.is_number();
        case Kind::Index:
            return value.is_number_unsigned() ||
                   (value.is_number_integer() && value.get<long long>() >= 0);
        case Kind::Boolean:
            return value.is_boolean();
    }
    return false;
}

const char* kind_name(Kind kind) {
    switch (kind) {
        case Kind::Object:
            return "an object";
        case Kind::Array:
            return "an array";
        case Kind::String:
            return "a string";
        case Kind::Number:
            return "a number";
        case Kind::Index:
            return "a non-negative integer";
        case Kind::Boolean:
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

void check_texture_info(const json& material, const char* key, const std::string& path) {
    const auto info = material.find(key);
    if (info == material.end()) return;
    check_object(*info, path + "." + key,
                 {{"index", Kind::Index},
                  {"texCoord", Kind::Index},
                  {"scale", Kind::Number},
                  {"strength", Kind::Number}});
}

void check_material(const json& material, const std::string& path) {
    check_object(material, path,
                 {{"pbrMetallicRoughness", Kind::Object},
                  {"emissiveFactor", Kind::Array},
                  {"alphaMode", Kind::String},
                  {"alphaCutoff", Kind::Number},
                  {"doubleSided", Kind::Boolean}});
    if (const auto pbr = material.find("pbrMetallicRoughness"); pbr != material.end()) {
        check_object(*pbr, path + ".pbrMetallicRoughness",
                     {{"baseColorFactor", Kind::Array},
                      {"metallicFactor", Kind::Number},
                      {"roughnessFactor", Kind::Number}});
        if (pbr->contains("baseColorFactor"))
            check_array_of((*pbr)["baseColorFactor"],
                           path + ".pbrMetallicRoughness.baseColorFactor", Kind::Number);
        check_texture_info(*pbr, "baseColorTexture", path + ".pbrMetallicRoughness");
        check_texture_info(*pbr, "metallicRoughnessTexture", path + ".pbrMetallicRoughness");
    }
    if (material.contains("emissiveFactor"))
        check_array_of(material["emissiveFactor"], path + ".emissiveFactor", Kind::Number);
    for (const char* key : {"normalTexture", "occlusionTexture", "emissiveTexture"})
        check_texture_info(material, key, path);
}

void check_mesh(const json& mesh, const std::string& path) {
    check_object(mesh, path, {{"primitives", Kind::Array}, {"weights", Kind::Array}});
    if (!mesh.contains("primitives")) wrong(path + ".primitives", "present (required)");
    const json& primitives = mesh["primitives"];
    for (std::size_t p = 0; p < primitives.size(); ++p) {
        const std::string where = path + ".primitives[" + std::to_string(p) + "]";
        check_object(primitives[p], where,
                     {{"attributes", Kind::Object},
                      {"indices", Kind::Index},
                      {"material", Kind::Index},
                      {"mode", Kind::Index},
                      {"targets", Kind::Array}});
        if (primitives[p].contains("attributes"))
            for (const auto& [name, accessor] : primitives[p]["attributes"].items())
                if (!is_kind(accessor, Kind::Index))
                    wrong(where + ".attributes." + name, "an accessor index");
    }
}

void check_node(const json& node, const std::string& path) {
    check_object(node, path,
                 {{"children", Kind::Array},
                  {"mesh", Kind::Index},
                  {"camera", Kind::Index},
                  {"skin", Kind::Index},
                  {"matrix", Kind::Array},
                  {"translation", Kind::Array},
                  {"rotation", Kind::Array},
                  {"scale", Kind::Array},
                  {"weights", Kind::Array}});
    if (node.contains("children"))
        check_array_of(node["children"], path + ".children", Kind::Index);
    for (const char* key : {"matrix", "translation", "rotation", "scale"})
        if (node.contains(key)) check_array_of(node[key], path + "." + key, Kind::Number);
}

void check_document(const json& root) {
    check_object(root, "the document",
                 {{"asset", Kind::Object},
                  {"scene", Kind::Index},
                  {"extensionsUsed", Kind::Array},
                  {"extensionsRequired", Kind::Array}});
    for_each_in(root, "scenes", [](const json& scene, const std::string& path) {
        check_object(scene, path, {{"nodes", Kind::Array}});
        if (scene.contains("nodes")) check_array_of(scene["nodes"], path + ".nodes", Kind::Index);
    });
    for_each_in(root, "nodes", check_node);
    for_each_in(root, "meshes", check_mesh);
    for_each_in(root, "materials", check_material);
    for_each_in(root, "accessors", [](const json& accessor, const std::string& path) {
        check_object(accessor, path,
                     {{"bufferView", Kind::Index},
                      {"byteOffset", Kind::Index},
                      {"componentType", Kind::Index},
                      {"normalized", Kind::Boolean},
                      {"count", Kind::Index},
                      {"type", Kind::String},
                      {"min", Kind::Array},
                      {"max", Kind::Array},
                      {"sparse", Kind::Object}});
    });
    for_each_in(root, "bufferViews", [](const json& view, const std::string& path) {
        check_object(view, path,
                     {{"buffer", Kind::Index},
                      {"byteOffset", Kind::Index},
                      {"byteLength", Kind::Index},
                      {"byteStride", Kind::Index},
                      {"target", Kind::Index}});
    });
    for_each_in(root, "buffers", [](const json& buffer, const std::string& path) {
        check_object(buffer, path, {{"uri", Kind::String}, {"byteLength", Kind::Index}});
    });
    for_each_in(root, "images", [](const json& image, const std::string& path) {
        check_object(
            image, path,
            {{"uri", Kind::String}, {"mimeType", Kind::String}, {"bufferView", Kind::Index}});
    });
    for_each_in(root, "textures", [](const json& texture, const std::string& path) {
        check_object(texture, path, {{"sampler", Kind::Index}, {"source", Kind::Index}});
    });
    for_each_in(root, "cameras", [](const json& camera, const std::string& path) {
        check_object(camera, path,
                     {{"type", Kind::String},
                      {"perspective", Kind::Object},
                      {"orthographic", Kind::Object}});
        if (camera.contains("perspective"))
            check_object(camera["perspective"], path + ".perspective",
                         {{"yfov", Kind::Number},
                          {"znear", Kind::Number},
                          {"zfar", Kind::Number},
                          {"aspectRatio", Kind::Number}});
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
