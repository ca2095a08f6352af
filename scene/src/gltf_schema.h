// gltf_schema.h: JSON type checks of a glTF document (glTF 2.0 spec §5, the JSON schema).
//
// tinygltf silently ignores a property of the wrong type (a "name" that is a number, a
// pbrMetallicRoughness that is an array, "scene": "hello"), so a malformed file would load as
// something else. This checks the types of the properties bvhsim reads, and of "name" and
// "extensions" everywhere, and throws std::runtime_error("wrong type: <path> must be ...").
#pragma once

#include <filesystem>
#include <string>

namespace bvhsim::scene::gltf {

/// Checks a .gltf file's JSON, or a .glb file's JSON chunk.
void check_json_types(const std::filesystem::path& file, bool binary);

}  // namespace bvhsim::scene::gltf
