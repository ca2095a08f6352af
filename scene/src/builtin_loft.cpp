// builtin_loft.cpp: "loft": a furnished room lit by an emissive
// area light in the ceiling, holding what the LOD method is sensitive to (the paper's §4
// discussion): a torus (the hole the paper names as a failure case), thin geometry (leaves,
// plates, a railing of thin bars), many small objects (a shelf of hundreds of boxes and
// spheres), a finely tessellated smooth blob, a mirror sphere, and several textured materials.
// About 0.9 M triangles. Units are metres, +Y up; the room spans x [-6, 6], y [0, 4],
// z [-5, 5]. Views: "room" (default; from the front wall across the room), "shelf" (the
// shelf of small objects and the torus).
#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "builtin_common.h"
#include "bvhsim/scene/builtin_scenes.h"
#include "procedural_textures.h"

namespace bvhsim::scene {

namespace {

using builtin::add_material;
using builtin::add_texture;

struct LoftMaterials {
    std::uint32_t floor, wall, brick, ceiling, light, rug, wood, fabric, ceramic, mirror, metal,
        leaf, pot, porcelain;
    std::uint32_t shelf_items[6];
};

LoftMaterials make_materials(Scene& scene) {
    LoftMaterials m{};
    const int wood =
        add_texture(scene, wood_texture(512, {0.55f, 0.35f, 0.18f}, {0.25f, 0.13f, 0.05f}, 8));
    const int checker =
        add_texture(scene, checker_texture(256, 8, {0.6f, 0.1f, 0.08f}, {0.85f, 0.8f, 0.6f}));
    const int brick =
        add_texture(scene, brick_texture(512, {0.5f, 0.18f, 0.1f}, {0.7f, 0.7f, 0.65f}));
    const int fabric =
        add_texture(scene, checker_texture(128, 32, {0.1f, 0.2f, 0.45f}, {0.15f, 0.3f, 0.55f}));
    const int leaf = add_texture(scene, leaf_texture(128));
    m.floor = add_material(scene, "floor wood", glm::vec3(1.0f), 0.4f, 0.0f, wood);
    m.wall = add_material(scene, "plaster", {0.75f, 0.73f, 0.7f}, 0.9f);
    m.brick = add_material(scene, "brick", glm::vec3(1.0f), 0.8f, 0.0f, brick);
    m.ceiling = add_material(scene, "ceiling", {0.8f, 0.8f, 0.8f}, 0.9f);
    m.light = add_material(scene, "area light", {0.9f, 0.9f, 0.9f}, 1.0f, 0.0f, -1,
                           {17.0f, 15.0f, 12.0f});
    m.rug = add_material(scene, "rug", glm::vec3(1.0f), 1.0f, 0.0f, checker);
    m.wood = add_material(scene, "table wood", glm::vec3(1.0f), 0.3f, 0.0f, wood);
    m.fabric = add_material(scene, "sofa fabric", glm::vec3(1.0f), 1.0f, 0.0f, fabric);
    m.ceramic = add_material(scene, "red ceramic", {0.7f, 0.08f, 0.05f}, 0.25f);
    m.mirror = add_material(scene, "mirror", {0.95f, 0.95f, 0.95f}, 0.05f, 1.0f);
    m.metal = add_material(scene, "brushed steel", {0.6f, 0.6f, 0.62f}, 0.35f, 1.0f);
    m.leaf = add_material(scene, "leaf", glm::vec3(1.0f), 0.6f, 0.0f, leaf);
    m.pot = add_material(scene, "terracotta", {0.55f, 0.25f, 0.12f}, 0.8f);
    m.porcelain = add_material(scene, "porcelain", {0.9f, 0.9f, 0.85f}, 0.15f);
    const glm::vec3 item_colors[6] = {{0.8f, 0.2f, 0.1f}, {0.1f, 0.5f, 0.2f}, {0.1f, 0.2f, 0.7f},
                                      {0.8f, 0.7f, 0.1f}, {0.6f, 0.1f, 0.6f}, {0.9f, 0.9f, 0.9f}};
    for (int i = 0; i < 6; ++i)
        m.shelf_items[i] = add_material(scene, "shelf item " + std::to_string(i), item_colors[i],
                                        0.2f + 0.15f * static_cast<float>(i), i == 5 ? 1.0f : 0.0f);
    return m;
}

void add_room(MeshBuilder& mesh, const LoftMaterials& m) {
    const float x0 = -6, x1 = 6, y1 = 4, z0 = -5, z1 = 5;
    mesh.set_material(m.floor);  // faces +y
    mesh.quad({x0, 0, z0}, {0, 0, z1 - z0}, {x1 - x0, 0, 0}, 24, 20, {3, 3});
    mesh.set_material(m.ceiling);  // faces -y
    mesh.quad({x0, y1, z0}, {x1 - x0, 0, 0}, {0, 0, z1 - z0}, 12, 10);
    mesh.set_material(m.brick);  // back wall z0, faces +z
    mesh.quad({x0, 0, z0}, {x1 - x0, 0, 0}, {0, y1, 0}, 24, 8, {3, 1});
    mesh.set_material(m.wall);
    mesh.quad({x0, 0, z1}, {0, y1, 0}, {x1 - x0, 0, 0}, 24, 8);  // front wall, faces -z
    mesh.quad({x0, 0, z0}, {0, y1, 0}, {0, 0, z1 - z0}, 8, 20);  // left wall, faces +x
    mesh.quad({x1, 0, z0}, {0, 0, z1 - z0}, {0, y1, 0}, 20, 8);  // right wall, faces -x
    mesh.set_material(m.light);
    builtin::add_ceiling_light(mesh, {-1.5f, y1 - 0.01f, -1.5f}, 3.0f, 2.0f);
}

/// The finely tessellated smooth object: a bumpy sphere, 2 * 400 * 800 triangles.
void add_blob(MeshBuilder& mesh, const LoftMaterials& m) {
    const int rings = 400, segments = 800;
    mesh.reserve_more(static_cast<std::size_t>(rings + 1) * (segments + 1),
                      static_cast<std::size_t>(2) * rings * segments);
    mesh.set_material(m.ceramic);
    const glm::vec3 center(0.0f, 1.0f, -2.6f);
    mesh.grid(segments, rings, glm::vec2(1.0f), [&](float u, float v, glm::vec3& p, glm::vec3& n) {
        const float theta = v * std::numbers::pi_v<float>,
                    phi = u * 2.0f * std::numbers::pi_v<float>;
        const glm::vec3 dir(std::sin(theta) * std::cos(phi), std::cos(theta),
                            -std::sin(theta) * std::sin(phi));
        const float bump = 1.0f + 0.08f * std::sin(5.0f * theta) * std::cos(4.0f * phi) +
                           0.04f * std::sin(9.0f * phi + 2.0f * theta);
        p = center + dir * (0.8f * bump);
        n = dir;  // approximate; the renderer may use the geometric normal
    });
}

void add_torus_and_mirror(MeshBuilder& mesh, const LoftMaterials& m) {
    mesh.set_material(m.metal);  // pedestals
    mesh.cylinder({-3.0f, 0.0f, -2.5f}, 0.3f, 0.6f, 48, true);
    mesh.cylinder({3.2f, 0.0f, -2.3f}, 0.35f, 0.3f, 48, true);
    // The torus stands upright, its hole facing the camera.
    mesh.set_material(m.porcelain);
    glm::mat4 frame = glm::translate(glm::mat4(1.0f), glm::vec3(-3.0f, 1.45f, -2.5f));
    mesh.set_transform(glm::rotate(frame, std::numbers::pi_v<float> * 0.5f, glm::vec3(1, 0, 0)));
    mesh.reserve_more(257 * 97, 2 * 256 * 96);
    mesh.torus(glm::vec3(0.0f), 0.6f, 0.22f, 256, 96);
    mesh.reset_transform();
    mesh.set_material(m.mirror);
    mesh.reserve_more(161 * 321, 2 * 160 * 320);
    mesh.sphere({3.2f, 1.0f, -2.3f}, 0.7f, 160, 320);
}

/// Many small objects: a shelf of 5 thin boards along the left wall, 80 items on each.
void add_shelf(MeshBuilder& mesh, const LoftMaterials& m, SplitMix64& random) {
    const float x = -5.75f, z0 = -4.0f, z1 = 1.0f;
    mesh.set_material(m.wood);
    for (int side = 0; side < 2; ++side)
        mesh.box({x - 0.2f, 0.0f, side ? z1 : z0 - 0.04f},
                 {x + 0.2f, 2.6f, side ? z1 + 0.04f : z0});
    for (int board = 0; board < 5; ++board) {
        const float y = 0.3f + 0.5f * static_cast<float>(board);
        mesh.set_material(m.wood);
        mesh.box({x - 0.2f, y - 0.02f, z0}, {x + 0.2f, y, z1});  // a thin plate, 2 cm
        for (int item = 0; item < 80; ++item) {
            const float z =
                z0 + 0.03f + (z1 - z0 - 0.06f) * (static_cast<float>(item) + 0.5f) / 80.0f;
            const float size = random.uniform(0.015f, 0.028f);
            const float dx = random.uniform(-0.12f, 0.12f);
            mesh.set_material(m.shelf_items[(board * 80 + item) % 6]);
            if ((item + board) % 2 == 0)
                mesh.sphere({x + dx, y + size, z}, size, 8, 16);
            else
                mesh.box({x + dx - size, y, z - size},
                         {x + dx + size, y + 2.0f * size * random.uniform(1.0f, 3.0f), z + size});
        }
    }
}

/// Thin geometry: plates stacked on the table, and a railing of thin bars.
void add_table_and_railing(MeshBuilder& mesh, const LoftMaterials& m) {
    mesh.set_material(m.wood);
    mesh.box({1.5f, 0.72f, 0.2f}, {3.7f, 0.76f, 1.4f}, 2, 1.0f);  // table top
    for (int leg = 0; leg < 4; ++leg) {
        const float lx = leg & 1 ? 3.6f : 1.6f, lz = leg & 2 ? 1.3f : 0.3f;
        mesh.box({lx - 0.03f, 0.0f, lz - 0.03f}, {lx + 0.03f, 0.72f, lz + 0.03f});
    }
    mesh.set_material(m.porcelain);
    for (int plate = 0; plate < 12; ++plate)  // 3 mm plates, 1 mm apart
        mesh.cylinder({2.2f, 0.76f + 0.004f * static_cast<float>(plate), 0.8f}, 0.13f, 0.003f, 64,
                      true);
    mesh.set_material(m.metal);
    const float rail_z = -4.3f;
    for (int bar = 0; bar < 80; ++bar) {  // 1 cm bars, 12 cm apart
        const float bx = -4.8f + 0.12f * static_cast<float>(bar);
        mesh.cylinder({bx, 0.0f, rail_z}, 0.006f, 1.0f, 12, false);
    }
    mesh.box({-4.85f, 1.0f, rail_z - 0.02f}, {4.75f, 1.03f, rail_z + 0.02f});
}

void add_furniture_and_plants(MeshBuilder& mesh, const LoftMaterials& m, SplitMix64& random) {
    mesh.set_material(m.rug);
    mesh.box({-2.0f, 0.0f, -1.0f}, {2.0f, 0.01f, 2.0f}, 4, 0.5f);
    mesh.set_material(m.fabric);  // a sofa against the right wall
    mesh.box({4.8f, 0.0f, -1.5f}, {5.9f, 0.45f, 1.5f}, 4, 1.0f);
    mesh.box({5.5f, 0.45f, -1.5f}, {5.9f, 1.0f, 1.5f}, 4, 1.0f);
    mesh.box({4.8f, 0.45f, -1.5f}, {5.9f, 0.7f, -1.3f}, 2, 1.0f);
    mesh.box({4.8f, 0.45f, 1.3f}, {5.9f, 0.7f, 1.5f}, 2, 1.0f);
    const glm::vec3 pots[3] = {{-4.6f, 0.0f, 2.8f}, {4.5f, 0.0f, -3.6f}, {0.8f, 0.76f, 0.5f}};
    const float heights[3] = {1.6f, 1.2f, 0.45f};
    for (int p = 0; p < 3; ++p) {
        mesh.set_material(m.pot);
        mesh.cylinder(pots[p], 0.12f + 0.05f * heights[p], 0.25f * heights[p], 32, true);
        mesh.set_material(m.leaf);
        builtin::add_plant(mesh, random, pots[p] + glm::vec3(0.0f, 0.2f * heights[p], 0.0f),
                           heights[p], 200, 8);
    }
}

}  // namespace

Scene make_loft_scene() {
    Scene scene;
    scene.name = "loft";
    const LoftMaterials materials = make_materials(scene);
    MeshBuilder mesh(scene);
    mesh.reserve_more(300000, 400000);
    SplitMix64 random(2022);
    add_room(mesh, materials);
    add_blob(mesh, materials);
    add_torus_and_mirror(mesh, materials);
    add_shelf(mesh, materials, random);
    add_table_and_railing(mesh, materials);
    add_furniture_and_plants(mesh, materials, random);
    builtin::set_views(scene, {{"room", {0.0f, 1.7f, 4.6f}, {0.0f, 1.1f, -2.0f}, 60.0f},
                               {"shelf", {-2.6f, 1.5f, 1.8f}, {-5.6f, 1.1f, -1.6f}, 55.0f}});
    return scene;
}

}  // namespace bvhsim::scene
