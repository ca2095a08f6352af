// builtin_city.cpp: "city", the large scene (about 10 M triangles) for scale: a 64 x 64 grid
// of buildings with tessellated facades and a dome on each roof, under a large emissive
// panel (the sky light). Views: "aerial" (default; over a corner of the grid toward the
// centre), "street" (standing in the street x = 0, looking down it).
#include "builtin_common.h"
#include "bvhsim/scene/builtin_scenes.h"
#include "procedural_textures.h"

namespace bvhsim::scene {

namespace {

constexpr int kBlocks = 64;           // buildings per side
constexpr float kBlockPitch = 24.0f;  // metres between building centres
constexpr int kFacadeColumns = 10, kFacadeRows = 24;
constexpr int kDomeRings = 12, kDomeSegments = 24;

/// Four facades (subdivided so the BVH sees real geometry), a roof and a dome.
void add_building(MeshBuilder& mesh, glm::vec3 center, float width, float depth, float height,
                  std::uint32_t facade, std::uint32_t roof) {
    const glm::vec3 lo = center - glm::vec3(width, 0.0f, depth) * 0.5f;
    const glm::vec3 x(width, 0, 0), y(0, height, 0), z(0, 0, depth);
    const glm::vec2 uv(1.0f, height / 40.0f);
    mesh.set_material(facade);
    mesh.quad(lo, x, y, kFacadeColumns, kFacadeRows, uv);                // -z face
    mesh.quad(lo + z, y, x, kFacadeRows, kFacadeColumns, {uv.y, uv.x});  // +z face
    mesh.quad(lo, y, z, kFacadeRows, kFacadeColumns, {uv.y, uv.x});      // -x face
    mesh.quad(lo + x, z, y, kFacadeColumns, kFacadeRows, uv);            // +x face
    mesh.set_material(roof);
    mesh.quad(lo + y, z, x);
    const float dome = 0.3f * std::min(width, depth);
    mesh.sphere(center + glm::vec3(0.0f, height, 0.0f), dome, kDomeRings, kDomeSegments);
}

}  // namespace

Scene make_city_scene() {
    Scene scene;
    scene.name = "city";
    const int facade = builtin::add_texture(
        scene, facade_texture(256, 4, 8, {0.55f, 0.5f, 0.45f}, {0.05f, 0.08f, 0.12f}));
    const int ground_texture = builtin::add_texture(
        scene, checker_texture(256, 16, {0.2f, 0.2f, 0.2f}, {0.3f, 0.3f, 0.28f}));
    const std::uint32_t facades[3] = {
        builtin::add_material(scene, "facade", glm::vec3(1.0f), 0.7f, 0.0f, facade),
        builtin::add_material(scene, "glass facade", {0.5f, 0.6f, 0.7f}, 0.1f, 1.0f),
        builtin::add_material(scene, "concrete", {0.5f, 0.5f, 0.5f}, 0.9f)};
    const std::uint32_t roof =
        builtin::add_material(scene, "roof", {0.3f, 0.3f, 0.35f}, 0.5f, 0.5f);
    const std::uint32_t ground =
        builtin::add_material(scene, "ground", glm::vec3(1.0f), 0.9f, 0.0f, ground_texture);
    const std::uint32_t sky = builtin::add_material(scene, "sky panel", glm::vec3(1.0f), 1.0f, 0.0f,
                                                    -1, {3.0f, 3.0f, 3.2f});

    const std::size_t facade_vertices = 4 * (kFacadeColumns + 1) * (kFacadeRows + 1);
    const std::size_t dome_vertices = (kDomeRings + 1) * (kDomeSegments + 1);
    const std::size_t per_building_triangles =
        8 * kFacadeColumns * kFacadeRows + 2 + 2 * kDomeRings * kDomeSegments;
    MeshBuilder mesh(scene);
    mesh.reserve_more(kBlocks * kBlocks * (facade_vertices + dome_vertices + 4) + 8,
                      kBlocks * kBlocks * per_building_triangles + 4);
    const float half = 0.5f * kBlockPitch * kBlocks;
    mesh.set_material(ground);
    mesh.quad({-half, 0.0f, -half}, {0, 0, 2 * half}, {2 * half, 0, 0}, 1, 1, {64, 64});
    SplitMix64 random(1234);
    for (int row = 0; row < kBlocks; ++row) {
        for (int column = 0; column < kBlocks; ++column) {
            const glm::vec3 center(-half + kBlockPitch * (static_cast<float>(column) + 0.5f), 0.0f,
                                   -half + kBlockPitch * (static_cast<float>(row) + 0.5f));
            const float width = random.uniform(10.0f, 18.0f), depth = random.uniform(10.0f, 18.0f);
            const float height =
                random.uniform(10.0f, 30.0f) + 60.0f * random.uniform() * random.uniform();
            add_building(mesh, center, width, depth, height, facades[random.next() % 3], roof);
        }
    }
    mesh.set_material(sky);
    builtin::add_ceiling_light(mesh, {-half * 0.5f, 400.0f, -half * 0.5f}, half, half);
    builtin::set_views(scene,
                       {{"aerial", {-half * 0.9f, 180.0f, half * 0.9f}, {0.0f, 0.0f, 0.0f}, 50.0f},
                        {"street", {0.0f, 1.7f, 300.0f}, {0.0f, 25.0f, -300.0f}, 60.0f}});
    return scene;
}

}  // namespace bvhsim::scene
