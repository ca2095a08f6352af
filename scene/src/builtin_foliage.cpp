// builtin_foliage.cpp: see builtin_foliage.h. Leaves are written straight into the mesh
// (no per-leaf transform) so that a tree of tens of thousands of leaves takes milliseconds.
#include "builtin_foliage.h"

#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

namespace bvhsim::scene::builtin {

namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

glm::vec3 random_direction(SplitMix64& random) {
    const float z = random.uniform(-1.0f, 1.0f);
    const float phi = random.uniform(0.0f, kTwoPi);
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    return {r * std::cos(phi), z, r * std::sin(phi)};
}

/// Any unit vector orthogonal to `n`.
glm::vec3 orthogonal(glm::vec3 n) {
    const glm::vec3 helper = std::abs(n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    return glm::normalize(glm::cross(helper, n));
}

/// One leaf from `stem` along `along` (unit), its blade facing `normal` (unit, orthogonal
/// to `along`): three stations (stem, middle, tip) of two vertices; the blade bends back by
/// `bend` x length at the tip. 4 triangles, or 2 with `stations` = 2.
void add_leaf(MeshBuilder& mesh, glm::vec3 stem, glm::vec3 along, glm::vec3 normal, float length,
              float width, float bend, int stations) {
    const glm::vec3 side = glm::cross(normal, along);
    const float half_widths[3] = {0.15f, 0.5f, 0.12f};
    const float positions[3] = {0.0f, 0.5f, 1.0f};
    std::uint32_t first = mesh.vertex_count();
    for (int s = 0; s < 3; ++s) {
        if (stations == 2 && s == 1) continue;
        const float u = positions[s];
        const glm::vec3 center = stem + along * (u * length) - normal * (bend * length * u * u);
        const float half = width * half_widths[s];
        mesh.add_vertex(center - side * half, normal, {u, 0.0f});
        mesh.add_vertex(center + side * half, normal, {u, 1.0f});
    }
    for (int s = 0; s + 1 < stations; ++s) {
        const std::uint32_t a = first + 2 * s, b = a + 1, c = a + 2, d = a + 3;
        mesh.add_triangle(a, c, d);
        mesh.add_triangle(a, d, b);
    }
}

/// A point uniformly inside the unit ball (rejection sampling: deterministic in the seed).
glm::vec3 in_unit_ball(SplitMix64& random) {
    for (;;) {
        const glm::vec3 p(random.uniform(-1.0f, 1.0f), random.uniform(-1.0f, 1.0f),
                          random.uniform(-1.0f, 1.0f));
        if (glm::dot(p, p) <= 1.0f) return p;
    }
}

void add_branches(MeshBuilder& mesh, SplitMix64& random, glm::vec3 top, const TreeShape& shape) {
    const glm::mat4 outer = mesh.transform();
    for (int b = 0; b < shape.branches; ++b) {
        const float yaw = kTwoPi * (static_cast<float>(b) + random.uniform()) /
                          static_cast<float>(shape.branches);
        const float tilt = random.uniform(0.6f, 1.1f);  // radians from vertical
        glm::mat4 frame = glm::translate(glm::mat4(1.0f), top);
        frame = glm::rotate(frame, yaw, glm::vec3(0, 1, 0));
        mesh.set_transform(outer * glm::rotate(frame, tilt, glm::vec3(0, 0, 1)));
        mesh.cylinder(glm::vec3(0.0f), shape.trunk_radius * 0.4f,
                      shape.canopy_radii.x * random.uniform(0.6f, 0.9f), 8, false);
    }
    mesh.set_transform(outer);
}

}  // namespace

void add_tree(MeshBuilder& mesh, SplitMix64& random, glm::vec3 base, const TreeShape& shape,
              std::uint32_t bark, std::uint32_t leaf) {
    mesh.reserve_more(static_cast<std::size_t>(shape.leaves) * 6 + 512,
                      static_cast<std::size_t>(shape.leaves) * 4 + 512);
    mesh.set_material(bark);
    mesh.cylinder(base, shape.trunk_radius, shape.trunk_height + shape.canopy_radii.y * 0.5f, 16,
                  false);
    const glm::vec3 top = base + glm::vec3(0.0f, shape.trunk_height, 0.0f);
    add_branches(mesh, random, top, shape);
    mesh.set_material(leaf);
    const glm::vec3 center = top + glm::vec3(0.0f, shape.canopy_radii.y * 0.8f, 0.0f);
    for (int l = 0; l < shape.leaves; ++l) {
        // Leaves crowd toward the canopy's skin: a point at radius r moves to r^0.65.
        glm::vec3 p = in_unit_ball(random);
        const float r = glm::length(p);
        if (r > 0.0f) p *= std::pow(r, -0.35f);
        const glm::vec3 stem = center + p * shape.canopy_radii;
        const glm::vec3 normal = random_direction(random);
        const glm::vec3 along = orthogonal(normal);
        const float turn = random.uniform(0.0f, kTwoPi);
        const glm::vec3 rotated =
            along * std::cos(turn) + glm::cross(normal, along) * std::sin(turn);
        const float length = shape.leaf_length * random.uniform(0.7f, 1.3f);
        add_leaf(mesh, stem, rotated, normal, length, length * 0.45f, random.uniform(0.0f, 0.3f),
                 3);
    }
}

void add_ivy(MeshBuilder& mesh, SplitMix64& random, glm::vec3 corner, glm::vec3 edge_u,
             glm::vec3 edge_v, glm::vec3 facing, int leaves, float depth) {
    mesh.reserve_more(static_cast<std::size_t>(leaves) * 4, static_cast<std::size_t>(leaves) * 2);
    for (int l = 0; l < leaves; ++l) {
        const float s = random.uniform();
        const float t = 1.0f - std::sqrt(random.uniform());  // denser near t = 0
        const glm::vec3 stem =
            corner + edge_u * s + edge_v * t + facing * random.uniform(0.01f, depth);
        // Ivy leaves face mostly out of the wall.
        const glm::vec3 normal = glm::normalize(facing + random_direction(random) * 0.6f);
        const glm::vec3 along = orthogonal(normal);
        const float length = random.uniform(0.06f, 0.12f);
        add_leaf(mesh, stem, along, normal, length, length * 0.8f, 0.0f, 2);
    }
}

}  // namespace bvhsim::scene::builtin
