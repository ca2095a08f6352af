// mesh_builder.h: appends procedural shapes to a Scene (the built-in scenes' toolbox).
//
// Every shape is a parametric grid in local coordinates, transformed by the current transform
// and given the current material. Zero-area triangles (sphere poles) are dropped. No per-
// triangle heap allocation: vertices and triangles go straight into the Scene's vectors, which
// callers reserve up front (reserve_*). Arithmetic is plain fp32 with no contraction, so the
// same inputs give the same bits on every run (docs/architecture.md §5, determinism).
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "bvhsim/scene/scene.h"

namespace bvhsim::scene {

class MeshBuilder {
  public:
    explicit MeshBuilder(Scene& scene) : m_scene(scene) {}

    /// Grows the Scene's arrays by this many more vertices and triangles.
    void reserve_more(std::size_t vertices, std::size_t triangles);

    void set_material(std::uint32_t material) { m_material = material; }
    /// Local-to-world transform for the shapes that follow (normals use its inverse
    /// transpose).
    void set_transform(const glm::mat4& transform);
    void reset_transform() { set_transform(glm::mat4(1.0f)); }
    /// The current transform (helpers that set their own compose with it and restore it).
    const glm::mat4& transform() const { return m_transform; }

    std::uint32_t add_vertex(glm::vec3 position, glm::vec3 normal, glm::vec2 uv);
    /// Adds the triangle unless its corners are collinear (zero area).
    void add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);

    /// A (u_steps x v_steps) grid over [0,1]^2: surface(u, v, &position, &normal) in local
    /// space; UVs are (u, v) * uv_scale.
    template <typename Surface>
    void grid(int u_steps, int v_steps, glm::vec2 uv_scale, Surface&& surface);

    /// A flat quad corner + s*edge_u + t*edge_v, facing cross(edge_u, edge_v).
    void quad(glm::vec3 corner, glm::vec3 edge_u, glm::vec3 edge_v, int u_steps = 1,
              int v_steps = 1, glm::vec2 uv_scale = glm::vec2(1.0f));
    /// An axis-aligned box with outward faces, each face a steps x steps grid.
    void box(glm::vec3 min, glm::vec3 max, int steps = 1, float uv_per_unit = 0.0f);
    /// A UV sphere (rings along latitude, segments along longitude).
    void sphere(glm::vec3 center, float radius, int rings, int segments);
    /// A torus around the local Y axis: major radius, minor (tube) radius.
    void torus(glm::vec3 center, float major_radius, float minor_radius, int major_steps,
               int minor_steps);
    /// An open cylinder along local +Y from base, plus a top and bottom disc when capped.
    void cylinder(glm::vec3 base, float radius, float height, int segments, bool capped);
    /// A disc facing +Y.
    void disc(glm::vec3 center, float radius, int segments, bool facing_up);

    std::uint32_t vertex_count() const {
        return static_cast<std::uint32_t>(m_scene.positions.size());
    }

  private:
    Scene& m_scene;
    std::uint32_t m_material = 0;
    glm::mat4 m_transform{1.0f};
    glm::mat3 m_normal_transform{1.0f};
    bool m_identity = true;
};

template <typename Surface>
void MeshBuilder::grid(int u_steps, int v_steps, glm::vec2 uv_scale, Surface&& surface) {
    const std::uint32_t first = vertex_count();
    const float du = 1.0f / static_cast<float>(u_steps);
    const float dv = 1.0f / static_cast<float>(v_steps);
    for (int j = 0; j <= v_steps; ++j) {
        for (int i = 0; i <= u_steps; ++i) {
            const float u = static_cast<float>(i) * du, v = static_cast<float>(j) * dv;
            glm::vec3 position, normal;
            surface(u, v, position, normal);
            add_vertex(position, normal, glm::vec2(u, v) * uv_scale);
        }
    }
    const auto row = static_cast<std::uint32_t>(u_steps + 1);
    for (int j = 0; j < v_steps; ++j) {
        for (int i = 0; i < u_steps; ++i) {
            const std::uint32_t v00 = first + static_cast<std::uint32_t>(j) * row + i;
            const std::uint32_t v10 = v00 + 1, v01 = v00 + row, v11 = v01 + 1;
            add_triangle(v00, v10, v11);
            add_triangle(v00, v11, v01);
        }
    }
}

}  // namespace bvhsim::scene
