// gltf_primitives.cpp: one mesh primitive (glTF 2.0 spec §3.7.2) into the Scene, in world
// space.
#include <cmath>
#include <stdexcept>
#include <string>

#include <tiny_gltf.h>

#include "gltf_accessor.h"
#include "gltf_internal.h"

namespace bvhsim::scene::gltf {

namespace {

int attribute(const tinygltf::Primitive& primitive, const char* name) {
    const auto found = primitive.attributes.find(name);
    return found == primitive.attributes.end() ? -1 : found->second;
}

/// Triangle corner indices: the index accessor, or 0, 1, 2, ... (non-indexed geometry).
std::vector<std::uint32_t> corner_indices(const tinygltf::Model& model,
                                          const tinygltf::Primitive& primitive,
                                          std::size_t vertex_count, const std::string& where) {
    std::vector<std::uint32_t> indices;
    if (primitive.indices >= 0) {
        indices = read_indices(model, primitive.indices);
    } else {
        indices.resize(vertex_count);
        for (std::size_t i = 0; i < vertex_count; ++i) indices[i] = static_cast<std::uint32_t>(i);
    }
    if (indices.size() % 3 != 0)
        throw std::runtime_error(where + ": " + std::to_string(indices.size()) +
                                 " indices are not a multiple of 3");
    for (std::size_t i = 0; i < indices.size(); ++i)
        if (indices[i] >= vertex_count)
            throw std::runtime_error(where + ": index " + std::to_string(i) + " = " +
                                     std::to_string(indices[i]) + " is out of range (" +
                                     std::to_string(vertex_count) + " vertices)");
    return indices;
}

void append_positions(const std::vector<float>& local, const glm::dmat4& world, Scene& scene,
                      const std::string& where) {
    for (std::size_t v = 0; v < local.size() / 3; ++v) {
        const glm::dvec4 p =
            world * glm::dvec4(local[3 * v], local[3 * v + 1], local[3 * v + 2], 1);
        const glm::vec3 position(p);
        if (!std::isfinite(local[3 * v]) || !std::isfinite(local[3 * v + 1]) ||
            !std::isfinite(local[3 * v + 2]) || !std::isfinite(position.x) ||
            !std::isfinite(position.y) || !std::isfinite(position.z))
            throw std::runtime_error(where + ": vertex " + std::to_string(v) +
                                     " has a non-finite position");
        scene.positions.push_back(position);
    }
}

/// Normals transform by the inverse transpose (spec §3.7.2.1 leaves it to the renderer);
/// unusable ones become 0 (= use the geometric normal, scene.h).
void append_normals(const std::vector<float>& local, std::size_t vertex_count,
                    const glm::dmat4& world, Scene& scene) {
    const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(world)));
    for (std::size_t v = 0; v < vertex_count; ++v) {
        if (local.empty()) {
            scene.normals.emplace_back(0.0f);
            continue;
        }
        const glm::dvec3 n =
            normal_matrix * glm::dvec3(local[3 * v], local[3 * v + 1], local[3 * v + 2]);
        const double length = glm::length(n);
        scene.normals.push_back(length > 0.0 && std::isfinite(length) ? glm::vec3(n / length)
                                                                      : glm::vec3(0.0f));
    }
}

void append_uvs(const std::vector<float>& local, std::size_t vertex_count, Scene& scene) {
    for (std::size_t v = 0; v < vertex_count; ++v) {
        const glm::vec2 uv =
            local.empty() ? glm::vec2(0.0f) : glm::vec2(local[2 * v], local[2 * v + 1]);
        scene.uvs.push_back(std::isfinite(uv.x) && std::isfinite(uv.y) ? uv : glm::vec2(0.0f));
    }
}

std::vector<float> optional_attribute(const tinygltf::Model& model, int accessor, int components,
                                      std::size_t vertex_count, const std::string& name,
                                      const std::string& where, const Warn& warn) {
    if (accessor < 0) return {};
    std::vector<float> values = read_floats(model, accessor, components);
    if (values.size() != vertex_count * components) {
        warn(where + ": " + name + " count differs from POSITION; ignored");
        return {};
    }
    return values;
}

}  // namespace

void append_primitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                      const glm::dmat4& world, std::uint32_t default_material, Scene& scene,
                      const std::string& where, const Warn& warn) {
    if (primitive.mode != TINYGLTF_MODE_TRIANGLES) {
        warn(where + ": mode " + std::to_string(primitive.mode) +
             " is not TRIANGLES (4); primitive skipped");
        return;
    }
    const int position_accessor = attribute(primitive, "POSITION");
    if (position_accessor < 0) {
        warn(where + ": no POSITION attribute; primitive skipped");
        return;
    }
    if (primitive.material >= 0 &&
        static_cast<std::size_t>(primitive.material) >= model.materials.size())
        throw std::runtime_error(where + ": material " + std::to_string(primitive.material) +
                                 " does not exist");
    const std::uint32_t material =
        primitive.material >= 0 ? static_cast<std::uint32_t>(primitive.material) : default_material;

    const std::vector<float> positions = read_floats(model, position_accessor, 3);
    const std::size_t vertex_count = positions.size() / 3;
    const std::vector<float> normals = optional_attribute(model, attribute(primitive, "NORMAL"), 3,
                                                          vertex_count, "NORMAL", where, warn);
    const std::vector<float> uvs = optional_attribute(model, attribute(primitive, "TEXCOORD_0"), 2,
                                                      vertex_count, "TEXCOORD_0", where, warn);
    const std::vector<std::uint32_t> indices =
        corner_indices(model, primitive, vertex_count, where);
    if (scene.positions.size() + vertex_count > std::numeric_limits<std::uint32_t>::max())
        throw std::runtime_error(where + ": more than 2^32 vertices in the scene");

    const auto base = static_cast<std::uint32_t>(scene.positions.size());
    append_positions(positions, world, scene, where);
    append_normals(normals, vertex_count, world, scene);
    append_uvs(uvs, vertex_count, scene);
    // A mirroring transform reverses the winding (spec §3.7.4); swap to keep it.
    const bool mirrored = glm::determinant(glm::dmat3(world)) < 0.0;
    for (std::size_t i = 0; i < indices.size(); i += 3) {
        const std::uint32_t a = base + indices[i];
        const std::uint32_t b = base + indices[i + (mirrored ? 2 : 1)];
        const std::uint32_t c = base + indices[i + (mirrored ? 1 : 2)];
        scene.triangles.push_back({a, b, c});
        scene.triangle_materials.push_back(material);
    }
}

}  // namespace bvhsim::scene::gltf
