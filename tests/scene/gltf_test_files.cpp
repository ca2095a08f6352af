// gltf_test_files.cpp: see gltf_test_files.h.
#include "gltf_test_files.h"

#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace bvhsim::test {

std::filesystem::path scratch_dir(const std::string& test_name) {
    const std::filesystem::path dir =
        std::filesystem::path(BVHSIM_BINARY_DIR) / "test_scratch" / test_name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

void write_file(const std::filesystem::path& file, const std::string& contents) {
    std::ofstream out(file, std::ios::binary);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
}

std::string read_file(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

namespace {

std::string base64(const std::vector<unsigned char>& bytes) {
    static const char* alphabet =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const unsigned value = bytes[i] << 16 | (i + 1 < bytes.size() ? bytes[i + 1] << 8 : 0) |
                               (i + 2 < bytes.size() ? bytes[i + 2] : 0);
        out += alphabet[(value >> 18) & 63];
        out += alphabet[(value >> 12) & 63];
        out += i + 1 < bytes.size() ? alphabet[(value >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? alphabet[value & 63] : '=';
    }
    return out;
}

}  // namespace

std::string one_triangle_gltf(const std::string& node_fields, const std::string& extra_nodes,
                              const std::string& scene_nodes, const float* positions) {
    // Buffer: 36 bytes of positions, then 3 uint16 indices (+2 bytes padding).
    std::vector<unsigned char> bytes(44, 0);
    std::memcpy(bytes.data(), positions ? positions : kTrianglePositions, 36);
    const std::uint16_t indices[3] = {0, 1, 2};
    std::memcpy(bytes.data() + 36, indices, 6);
    return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": )" + scene_nodes +
           R"(}],
 "nodes": [{)" +
           node_fields + "}" + extra_nodes + R"(],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
 "accessors": [
  {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [1,1,0]},
  {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                 {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
 "buffers": [{"byteLength": 44, "uri": "data:application/octet-stream;base64,)" +
           base64(bytes) + R"("}]})";
}

}  // namespace bvhsim::test
