// gltf_test_files.h: glTF files for the loader tests: Debian's assimp-testmodels package and
// small files the tests write themselves.
#pragma once

#include <filesystem>
#include <string>

namespace bvhsim::test {

/// assimp-testmodels' glTF 2.0 folder (Debian package assimp-testmodels).
inline const std::filesystem::path kAssimpGltfDir = "/usr/share/assimp/models/glTF2";

/// A fresh empty directory under the build tree for files a test writes.
std::filesystem::path scratch_dir(const std::string& test_name);

/// Writes text or bytes to a file.
void write_file(const std::filesystem::path& file, const std::string& contents);
std::string read_file(const std::filesystem::path& file);

/// A minimal glTF with one triangle (positions + indices in a base64 buffer), with the node
/// JSON given (e.g. "\"mesh\": 0, \"matrix\": [...]"), and optional extra top-level JSON.
std::string one_triangle_gltf(const std::string& node_fields, const std::string& extra_nodes = "",
                              const std::string& scene_nodes = "[0]",
                              const float* positions = nullptr);

/// The positions (3 x vec3) of the one triangle in one_triangle_gltf.
inline constexpr float kTrianglePositions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};

}  // namespace bvhsim::test
