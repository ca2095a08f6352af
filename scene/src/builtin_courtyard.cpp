// builtin_courtyard.cpp: "courtyard", the default scene: a cloister in the manner of the AMD
// LOD paper's test scenes (Bistro, San Miguel; its §5): dense, porous geometry where most
// ambient-occlusion rays end on something after a deep descent, and whose node image (about
// 2.2 M triangles) outgrows a 128 MB last-level cache.
//
// A square courtyard, x and z in [-10, 10], paved with cobblestones, with a fountain in the
// middle and twelve trees whose canopies of tiny leaves overlap, bushes and benches; around it
// four two-storey arcades (x, z in [-13, 13], roof at 8 m): columns, arches, a balustrade of
// thin balusters, ivy on the back walls, cafe tables, chairs, crates and potted plants, and
// lanterns (emitters) under the arches; a sky panel (an emitter) 12 m up. Units are metres,
// +Y up. Views: "gallery" (default; from the upper gallery across the trees), "garden"
// (standing under the trees, looking at the fountain and the far arcade), "arcade" (along
// the ground-floor gallery).
#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "builtin_common.h"
#include "builtin_foliage.h"
#include "bvhsim/scene/builtin_scenes.h"
#include "procedural_textures.h"

namespace bvhsim::scene {

namespace {

using builtin::add_material;
using builtin::add_texture;

constexpr float kInner = 10.0f;  // the open courtyard's half-width
constexpr float kOuter = 13.0f;  // the arcades' outer walls
constexpr float kStorey = 4.0f;  // floor-to-floor height
constexpr float kColumnPitch = 2.5f;
constexpr int kTreeLeaves = 36000;

struct CourtyardMaterials {
    std::uint32_t cobble, mortar, tiles, wall, plaster, stone, bark, leaf, ivy, wood, metal,
        terracotta, water, lantern, sky, fabric;
};

CourtyardMaterials make_materials(Scene& scene) {
    CourtyardMaterials m{};
    const int leaf = add_texture(scene, leaf_texture(128));
    const int brick =
        add_texture(scene, brick_texture(512, {0.55f, 0.3f, 0.18f}, {0.7f, 0.68f, 0.6f}));
    const int tiles =
        add_texture(scene, checker_texture(256, 8, {0.5f, 0.18f, 0.1f}, {0.75f, 0.7f, 0.6f}));
    const int wood =
        add_texture(scene, wood_texture(256, {0.5f, 0.32f, 0.16f}, {0.22f, 0.12f, 0.05f}, 4));
    const int bark =
        add_texture(scene, wood_texture(128, {0.25f, 0.2f, 0.15f}, {0.1f, 0.08f, 0.06f}, 1));
    const int facade =
        add_texture(scene, facade_texture(256, 4, 2, {0.8f, 0.72f, 0.55f}, {0.08f, 0.1f, 0.12f}));
    const int fabric =
        add_texture(scene, checker_texture(64, 16, {0.6f, 0.1f, 0.1f}, {0.85f, 0.82f, 0.75f}));
    m.cobble = add_material(scene, "cobblestone", {0.45f, 0.43f, 0.4f}, 0.8f);
    m.mortar = add_material(scene, "earth", {0.2f, 0.17f, 0.13f}, 1.0f);
    m.tiles = add_material(scene, "terracotta tiles", glm::vec3(1.0f), 0.6f, 0.0f, tiles);
    m.wall = add_material(scene, "brick wall", glm::vec3(1.0f), 0.85f, 0.0f, brick);
    m.plaster = add_material(scene, "facade", glm::vec3(1.0f), 0.8f, 0.0f, facade);
    m.stone = add_material(scene, "sandstone", {0.72f, 0.64f, 0.5f}, 0.7f);
    m.bark = add_material(scene, "bark", glm::vec3(1.0f), 0.9f, 0.0f, bark);
    m.leaf = add_material(scene, "leaf", glm::vec3(1.0f), 0.6f, 0.0f, leaf);
    m.ivy = add_material(scene, "ivy", {0.55f, 0.8f, 0.5f}, 0.5f, 0.0f, leaf);
    m.wood = add_material(scene, "wood", glm::vec3(1.0f), 0.5f, 0.0f, wood);
    m.metal = add_material(scene, "wrought iron", {0.2f, 0.2f, 0.22f}, 0.4f, 1.0f);
    m.terracotta = add_material(scene, "terracotta pot", {0.6f, 0.28f, 0.14f}, 0.8f);
    m.water = add_material(scene, "water", {0.6f, 0.7f, 0.75f}, 0.05f, 1.0f);
    m.lantern =
        add_material(scene, "lantern", {0.9f, 0.9f, 0.9f}, 1.0f, 0.0f, -1, {24.0f, 18.0f, 10.0f});
    m.sky = add_material(scene, "sky panel", glm::vec3(1.0f), 1.0f, 0.0f, -1, {2.6f, 2.9f, 3.4f});
    m.fabric = add_material(scene, "awning fabric", glm::vec3(1.0f), 1.0f, 0.0f, fabric);
    return m;
}

/// Cobblestones over the open courtyard (small boxes with gaps), on a bed of earth.
void add_pavement(MeshBuilder& mesh, const CourtyardMaterials& m, SplitMix64& random) {
    mesh.set_material(m.mortar);
    mesh.quad({-kOuter, 0.0f, -kOuter}, {0, 0, 2 * kOuter}, {2 * kOuter, 0, 0}, 4, 4);
    const float pitch = 0.3f;
    const int stones = static_cast<int>(2.0f * kInner / pitch);
    mesh.reserve_more(static_cast<std::size_t>(stones) * stones * 24,
                      static_cast<std::size_t>(stones) * stones * 12);
    mesh.set_material(m.cobble);
    for (int i = 0; i < stones; ++i) {
        for (int j = 0; j < stones; ++j) {
            const float x = -kInner + pitch * static_cast<float>(i) + 0.02f;
            const float z = -kInner + pitch * static_cast<float>(j) + 0.02f;
            const float size = pitch - 0.04f - random.uniform(0.0f, 0.03f);
            mesh.box({x, 0.0f, z}, {x + size, random.uniform(0.03f, 0.06f), z + size});
        }
    }
}

/// The face of an arcade between two columns: a strip from the arch's curve up to `top` at
/// each x (the spandrel), at depth z facing `facing_z` (+1 or -1), and the arch's soffit.
void add_arch(MeshBuilder& mesh, float center_x, float spring, float radius, float top, float z0,
              float z1) {
    constexpr float kPi = std::numbers::pi_v<float>;
    for (int side = 0; side < 2; ++side) {
        const float z = side == 0 ? z1 : z0;
        mesh.grid(16, 2, glm::vec2(1.0f), [&](float u, float v, glm::vec3& p, glm::vec3& n) {
            const float phi = side == 0 ? u * kPi : (1.0f - u) * kPi;
            const float x = center_x + radius * std::cos(phi);
            const float curve = spring + radius * std::sin(phi);
            p = {x, curve + (top - curve) * v, z};
            n = {0.0f, 0.0f, side == 0 ? 1.0f : -1.0f};
        });
    }
    mesh.grid(16, 1, glm::vec2(1.0f), [&](float u, float v, glm::vec3& p, glm::vec3& n) {
        const float phi = u * kPi;
        p = {center_x + radius * std::cos(phi), spring + radius * std::sin(phi),
             z0 + (z1 - z0) * v};
        n = -glm::vec3(std::cos(phi), std::sin(phi), 0.0f);
    });
}

/// One storey of columns and arches along the inner edge (local frame: the wing runs along x,
/// the courtyard is at +z), from height `floor`.
void add_colonnade(MeshBuilder& mesh, const CourtyardMaterials& m, float floor, float radius) {
    const float z = -kInner - 0.25f;
    const int columns = static_cast<int>(2.0f * kInner / kColumnPitch) + 1;
    const float column_height = kStorey - 1.5f;
    mesh.set_material(m.stone);
    for (int c = 0; c < columns; ++c) {
        const float x = -kInner + kColumnPitch * static_cast<float>(c);
        mesh.box({x - 0.3f, floor, z - 0.3f}, {x + 0.3f, floor + 0.2f, z + 0.3f});  // base
        mesh.cylinder({x, floor + 0.2f, z}, radius, column_height - 0.4f, 24, false);
        mesh.box({x - 0.3f, floor + column_height - 0.2f, z - 0.3f},
                 {x + 0.3f, floor + column_height, z + 0.3f});  // capital
    }
    for (int c = 0; c + 1 < columns; ++c) {
        const float x = -kInner + kColumnPitch * (static_cast<float>(c) + 0.5f);
        add_arch(mesh, x, floor + column_height, kColumnPitch * 0.5f - 0.3f, floor + kStorey - 0.2f,
                 z - 0.3f, z + 0.3f);
    }
}

/// Balustrade of the upper gallery: a handrail on thin balusters, 14 cm apart.
void add_balustrade(MeshBuilder& mesh, const CourtyardMaterials& m) {
    const float z = -kInner - 0.25f, floor = kStorey;
    mesh.set_material(m.stone);
    for (float x = -kInner + 0.15f; x < kInner - 0.1f; x += 0.14f)
        mesh.cylinder({x, floor, z}, 0.025f, 0.9f, 8, false);
    mesh.box({-kInner, floor + 0.9f, z - 0.08f}, {kInner, floor + 0.98f, z + 0.08f});
}

/// Cafe tables with chairs, crates and potted plants on the ground-floor gallery.
void add_clutter(MeshBuilder& mesh, const CourtyardMaterials& m, SplitMix64& random) {
    for (int t = 0; t < 4; ++t) {
        const float x = -7.5f + 5.0f * static_cast<float>(t), z = -11.6f;
        mesh.set_material(m.wood);
        mesh.cylinder({x, 0.72f, z}, 0.4f, 0.03f, 32, true);
        mesh.set_material(m.metal);
        mesh.cylinder({x, 0.0f, z}, 0.03f, 0.72f, 8, false);
        for (int c = 0; c < 3; ++c) {
            const float angle = 2.1f * static_cast<float>(c) + random.uniform(0.0f, 0.5f);
            const glm::vec3 seat(x + 0.65f * std::cos(angle), 0.0f, z + 0.65f * std::sin(angle));
            mesh.set_material(m.wood);
            mesh.box(seat + glm::vec3(-0.2f, 0.42f, -0.2f), seat + glm::vec3(0.2f, 0.46f, 0.2f));
            mesh.set_material(m.metal);
            for (int leg = 0; leg < 4; ++leg) {
                const glm::vec3 foot =
                    seat + glm::vec3(leg & 1 ? 0.17f : -0.17f, 0.0f, leg & 2 ? 0.17f : -0.17f);
                mesh.box(foot - glm::vec3(0.015f, 0.0f, 0.015f),
                         foot + glm::vec3(0.015f, 0.42f, 0.015f));
            }
        }
        mesh.set_material(m.wood);  // a stack of crates by the wall
        for (int k = 0; k < 3; ++k)
            mesh.box({x + 1.6f, 0.45f * static_cast<float>(k), -12.9f},
                     {x + 2.1f, 0.45f * static_cast<float>(k) + 0.42f, -12.4f}, 2, 1.0f);
        const glm::vec3 pot(x + 2.3f, 0.0f, -10.9f);
        mesh.set_material(m.terracotta);
        mesh.cylinder(pot, 0.22f, 0.4f, 24, true);
        mesh.set_material(m.leaf);
        builtin::add_plant(mesh, random, pot + glm::vec3(0.0f, 0.35f, 0.0f), 1.1f, 160, 6);
    }
    mesh.set_material(m.lantern);  // lanterns hanging in each arch of the ground floor
    for (int l = 0; l < 8; ++l) {
        const float x = -kInner + kColumnPitch * (static_cast<float>(l) + 0.5f);
        mesh.box({x - 0.12f, 3.0f, -10.37f}, {x + 0.12f, 3.3f, -10.13f});
    }
}

/// One wing of the arcade in its local frame (along x, courtyard at +z).
void add_wing(MeshBuilder& mesh, const CourtyardMaterials& m, SplitMix64& random) {
    mesh.set_material(m.tiles);  // gallery floors (ground and upper)
    mesh.quad({-kOuter, 0.01f, -kOuter}, {0, 0, kOuter - kInner}, {2 * kOuter, 0, 0}, 2, 8,
              {2, 16});
    mesh.box({-kOuter, kStorey - 0.2f, -kOuter}, {kOuter, kStorey, -kInner - 0.25f}, 2, 0.5f);
    mesh.set_material(m.stone);  // roof slab with a parapet
    mesh.box({-kOuter, 2 * kStorey - 0.2f, -kOuter}, {kOuter, 2 * kStorey, -kInner - 0.25f}, 2);
    mesh.box({-kOuter, 2 * kStorey, -kInner - 0.45f},
             {kOuter, 2 * kStorey + 0.6f, -kInner - 0.25f});
    mesh.set_material(m.plaster);  // the back wall with its windows, facing the courtyard
    mesh.quad({-kOuter, 0.0f, -kOuter}, {2 * kOuter, 0, 0}, {0, 2 * kStorey, 0}, 26, 8, {6, 2});
    add_colonnade(mesh, m, 0.0f, 0.22f);
    add_colonnade(mesh, m, kStorey, 0.17f);
    add_balustrade(mesh, m);
    add_clutter(mesh, m, random);
    mesh.set_material(m.ivy);
    builtin::add_ivy(mesh, random, {-kOuter, 0.0f, -kOuter + 0.02f}, {2 * kOuter, 0, 0},
                     {0, 2 * kStorey - 0.3f, 0}, {0, 0, 1}, 16000, 0.15f);
}

void add_fountain(MeshBuilder& mesh, const CourtyardMaterials& m) {
    mesh.set_material(m.stone);
    mesh.cylinder({0, 0, 0}, 2.0f, 0.5f, 96, false);
    mesh.cylinder({0, 0, 0}, 1.8f, 0.5f, 96, false);
    mesh.torus({0, 0.5f, 0}, 1.9f, 0.1f, 128, 12);
    mesh.cylinder({0, 0, 0}, 0.25f, 1.5f, 32, false);
    mesh.torus({0, 1.5f, 0}, 0.6f, 0.08f, 64, 12);
    mesh.disc({0, 1.45f, 0}, 0.6f, 48, true);
    mesh.set_material(m.water);
    mesh.disc({0, 0.4f, 0}, 1.8f, 96, true);
}

/// Twelve trees: eight in a ring around the fountain, four near the corners; bushes and
/// benches between them.
void add_garden(MeshBuilder& mesh, const CourtyardMaterials& m, SplitMix64& random) {
    constexpr float kPi = std::numbers::pi_v<float>;
    builtin::TreeShape tree;
    tree.leaves = kTreeLeaves;
    for (int t = 0; t < 12; ++t) {
        glm::vec3 base;
        if (t < 8) {
            const float angle = kPi * 0.25f * (static_cast<float>(t) + 0.5f);
            base = {5.6f * std::cos(angle), 0.0f, 5.6f * std::sin(angle)};
        } else {
            base = {t & 1 ? 7.6f : -7.6f, 0.0f, t & 2 ? 7.6f : -7.6f};
        }
        tree.trunk_height = random.uniform(2.6f, 3.4f);
        tree.canopy_radii = {random.uniform(2.5f, 3.1f), random.uniform(1.8f, 2.3f),
                             random.uniform(2.5f, 3.1f)};
        builtin::add_tree(mesh, random, base, tree, m.bark, m.leaf);
    }
    builtin::TreeShape bush;
    bush.trunk_height = 0.15f;
    bush.trunk_radius = 0.05f;
    bush.canopy_radii = {0.8f, 0.55f, 0.8f};
    bush.leaves = 3000;
    bush.leaf_length = 0.1f;
    bush.branches = 3;
    for (int b = 0; b < 16; ++b) {
        const float angle = kPi * 0.125f * static_cast<float>(b);
        const float radius = b % 2 ? 8.8f : 3.4f;
        builtin::add_tree(mesh, random, {radius * std::cos(angle), 0.0f, radius * std::sin(angle)},
                          bush, m.bark, m.ivy);
    }
    for (int b = 0; b < 4; ++b) {  // benches facing the fountain
        glm::mat4 frame =
            glm::rotate(glm::mat4(1.0f), kPi * 0.5f * static_cast<float>(b), glm::vec3(0, 1, 0));
        mesh.set_transform(glm::translate(frame, glm::vec3(0.0f, 0.0f, 3.0f)));
        mesh.set_material(m.wood);
        for (int slat = 0; slat < 5; ++slat)
            mesh.box({-0.9f, 0.42f, -0.25f + 0.1f * static_cast<float>(slat)},
                     {0.9f, 0.45f, -0.18f + 0.1f * static_cast<float>(slat)});
        mesh.set_material(m.metal);
        for (int leg = 0; leg < 2; ++leg)
            mesh.box({leg ? 0.75f : -0.8f, 0.0f, -0.25f}, {leg ? 0.8f : -0.75f, 0.42f, 0.25f});
    }
    mesh.reset_transform();
}

}  // namespace

Scene make_courtyard_scene() {
    constexpr float kPi = std::numbers::pi_v<float>;
    Scene scene;
    scene.name = "courtyard";
    const CourtyardMaterials materials = make_materials(scene);
    MeshBuilder mesh(scene);
    mesh.reserve_more(3'400'000, 2'250'000);  // measured: 3.34 M vertices, 2.20 M triangles
    SplitMix64 random(1580);
    add_pavement(mesh, materials, random);
    for (int wing = 0; wing < 4; ++wing) {
        // Each wing is built once in its local frame and turned about +Y into place.
        mesh.set_transform(glm::rotate(glm::mat4(1.0f), kPi * 0.5f * static_cast<float>(wing),
                                       glm::vec3(0, 1, 0)));
        add_wing(mesh, materials, random);
        mesh.reset_transform();
    }
    add_fountain(mesh, materials);
    add_garden(mesh, materials, random);
    mesh.set_material(materials.sky);
    builtin::add_ceiling_light(mesh, {-kInner, 12.0f, -kInner}, 2 * kInner, 2 * kInner);
    builtin::set_views(scene, {{"gallery", {-11.8f, 5.7f, 6.25f}, {3.0f, 2.5f, -1.0f}, 60.0f},
                               {"garden", {1.5f, 1.7f, 8.6f}, {-0.8f, 2.2f, -10.0f}, 65.0f},
                               {"arcade", {-12.3f, 1.7f, -11.5f}, {10.0f, 1.6f, -11.2f}, 55.0f}});
    return scene;
}

}  // namespace bvhsim::scene
