// mesh_builder.cpp: see mesh_builder.h.
#include "mesh_builder.h"

#include <cmath>
#include <numbers>

namespace bvhsim::scene {

namespace {
constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;
constexpr float kPi = std::numbers::pi_v<float>;
}  // namespace

void MeshBuilder::reserve_more(std::size_t vertices, std::size_t triangles) {
    m_scene.positions.reserve(m_scene.positions.size() + vertices);
    m_scene.normals.reserve(m_scene.normals.size() + vertices);
    m_scene.uvs.reserve(m_scene.uvs.size() + vertices);
    m_scene.triangles.reserve(m_scene.triangles.size() + triangles);
    m_scene.triangle_materials.reserve(m_scene.triangle_materials.size() + triangles);
}

void MeshBuilder::set_transform(const glm::mat4& transform) {
    m_transform = transform;
    m_normal_transform = glm::transpose(glm::inverse(glm::mat3(transform)));
    m_identity = transform == glm::mat4(1.0f);
}

std::uint32_t MeshBuilder::add_vertex(glm::vec3 position, glm::vec3 normal, glm::vec2 uv) {
    if (!m_identity) {
        position = glm::vec3(m_transform * glm::vec4(position, 1.0f));
        normal = m_normal_transform * normal;
    }
    const float length = glm::length(normal);
    m_scene.positions.push_back(position);
    m_scene.normals.push_back(length > 0.0f ? normal / length : glm::vec3(0.0f));
    m_scene.uvs.push_back(uv);
    return vertex_count() - 1;
}

void MeshBuilder::add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const glm::vec3& pa = m_scene.positions[a];
    const glm::vec3 cross = glm::cross(m_scene.positions[b] - pa, m_scene.positions[c] - pa);
    if (cross.x == 0.0f && cross.y == 0.0f && cross.z == 0.0f) return;
    m_scene.triangles.push_back({a, b, c});
    m_scene.triangle_materials.push_back(m_material);
}

void MeshBuilder::quad(glm::vec3 corner, glm::vec3 edge_u, glm::vec3 edge_v, int u_steps,
                       int v_steps, glm::vec2 uv_scale) {
    const glm::vec3 normal = glm::normalize(glm::cross(edge_u, edge_v));
    grid(u_steps, v_steps, uv_scale, [&](float u, float v, glm::vec3& p, glm::vec3& n) {
        p = corner + edge_u * u + edge_v * v;
        n = normal;
    });
}

void MeshBuilder::box(glm::vec3 min, glm::vec3 max, int steps, float uv_per_unit) {
    const glm::vec3 size = max - min;
    const auto uv = [&](float a, float b) {
        return uv_per_unit > 0.0f ? glm::vec2(a, b) * uv_per_unit : glm::vec2(1.0f);
    };
    const glm::vec3 x(size.x, 0, 0), y(0, size.y, 0), z(0, 0, size.z);
    // Each face: corner, edge_u, edge_v with cross(edge_u, edge_v) pointing outward.
    quad(min, z, y, steps, steps, uv(size.z, size.y));      // -x
    quad(min + x, y, z, steps, steps, uv(size.y, size.z));  // +x
    quad(min, x, z, steps, steps, uv(size.x, size.z));      // -y
    quad(min + y, z, x, steps, steps, uv(size.z, size.x));  // +y
    quad(min, y, x, steps, steps, uv(size.y, size.x));      // -z
    quad(min + z, x, y, steps, steps, uv(size.x, size.y));  // +z
}

void MeshBuilder::sphere(glm::vec3 center, float radius, int rings, int segments) {
    grid(segments, rings, glm::vec2(1.0f), [&](float u, float v, glm::vec3& p, glm::vec3& n) {
        const float theta = v * kPi, phi = u * kTwoPi;
        n = glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                      -std::sin(theta) * std::sin(phi));
        p = center + n * radius;
    });
}

void MeshBuilder::torus(glm::vec3 center, float major_radius, float minor_radius, int major_steps,
                        int minor_steps) {
    grid(major_steps, minor_steps, glm::vec2(8.0f, 2.0f),
         [&](float u, float v, glm::vec3& p, glm::vec3& n) {
             const float phi = u * kTwoPi, theta = v * kTwoPi;
             const glm::vec3 ring(std::cos(phi), 0.0f, -std::sin(phi));
             n = ring * std::cos(theta) + glm::vec3(0.0f, std::sin(theta), 0.0f);
             p = center + ring * major_radius + n * minor_radius;
         });
}

void MeshBuilder::cylinder(glm::vec3 base, float radius, float height, int segments, bool capped) {
    grid(segments, 1, glm::vec2(1.0f), [&](float u, float v, glm::vec3& p, glm::vec3& n) {
        const float phi = u * kTwoPi;
        n = glm::vec3(std::cos(phi), 0.0f, -std::sin(phi));
        p = base + n * radius + glm::vec3(0.0f, v * height, 0.0f);
    });
    if (!capped) return;
    disc(base, radius, segments, false);
    disc(base + glm::vec3(0.0f, height, 0.0f), radius, segments, true);
}

void MeshBuilder::disc(glm::vec3 center, float radius, int segments, bool facing_up) {
    const glm::vec3 normal(0.0f, facing_up ? 1.0f : -1.0f, 0.0f);
    const std::uint32_t hub = add_vertex(center, normal, glm::vec2(0.5f));
    const std::uint32_t first = vertex_count();
    for (int s = 0; s <= segments; ++s) {
        const float phi = static_cast<float>(s) / static_cast<float>(segments) * kTwoPi;
        const glm::vec3 offset(std::cos(phi), 0.0f, -std::sin(phi));
        add_vertex(center + offset * radius, normal,
                   glm::vec2(0.5f) + glm::vec2(offset.x, offset.z) * 0.5f);
    }
    for (int s = 0; s < segments; ++s) {
        const std::uint32_t a = first + s, b = a + 1;
        if (facing_up)
            add_triangle(hub, a, b);
        else
            add_triangle(hub, b, a);
    }
}

}  // namespace bvhsim::scene
