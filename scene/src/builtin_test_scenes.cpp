// builtin_test_scenes.cpp: small single-purpose scenes for tests and experiments.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "builtin_common.h"
#include "bvhsim/scene/builtin_scenes.h"
#include "procedural_textures.h"

namespace bvhsim::scene {

namespace {

/// A floor and a ceiling light around the origin, for the small object scenes.
void add_floor_and_light(Scene& scene, MeshBuilder& mesh, float half, float light_height) {
    const std::uint32_t floor = builtin::add_material(scene, "floor", {0.6f, 0.6f, 0.6f}, 0.8f);
    const std::uint32_t light = builtin::add_material(scene, "light", glm::vec3(1.0f), 1.0f, 0.0f,
                                                      -1, {10.0f, 10.0f, 10.0f});
    mesh.set_material(floor);
    mesh.quad({-half, 0, -half}, {0, 0, 2 * half}, {2 * half, 0, 0}, 4, 4);
    mesh.set_material(light);
    builtin::add_ceiling_light(mesh, {-0.5f, light_height, -0.5f}, 1.0f, 1.0f);
}

}  // namespace

Scene make_cornell_scene() {
    // After the Cornell box (Goral et al. 1984): a 2 m room, red and green side walls, a light
    // in the ceiling, a tall and a short block.
    Scene scene;
    scene.name = "cornell";
    const std::uint32_t white = builtin::add_material(scene, "white", {0.73f, 0.73f, 0.73f}, 0.9f);
    const std::uint32_t red = builtin::add_material(scene, "red", {0.65f, 0.05f, 0.05f}, 0.9f);
    const std::uint32_t green = builtin::add_material(scene, "green", {0.12f, 0.45f, 0.15f}, 0.9f);
    const std::uint32_t light = builtin::add_material(scene, "light", glm::vec3(0.78f), 1.0f, 0.0f,
                                                      -1, {17.0f, 12.0f, 4.0f});
    MeshBuilder mesh(scene);
    mesh.set_material(white);
    mesh.quad({-1, 0, -1}, {0, 0, 2}, {2, 0, 0}, 4, 4);  // floor, up
    mesh.quad({-1, 2, -1}, {2, 0, 0}, {0, 0, 2}, 4, 4);  // ceiling, down
    mesh.quad({-1, 0, -1}, {2, 0, 0}, {0, 2, 0}, 4, 4);  // back, +z
    mesh.set_material(red);
    mesh.quad({-1, 0, -1}, {0, 2, 0}, {0, 0, 2}, 4, 4);  // left, +x
    mesh.set_material(green);
    mesh.quad({1, 0, -1}, {0, 0, 2}, {0, 2, 0}, 4, 4);  // right, -x
    mesh.set_material(light);
    builtin::add_ceiling_light(mesh, {-0.25f, 1.99f, -0.25f}, 0.5f, 0.5f);
    mesh.set_material(white);
    mesh.set_transform(glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(-0.35f, 0.0f, -0.3f)),
                                   0.3f, glm::vec3(0, 1, 0)));
    mesh.box({-0.3f, 0.0f, -0.3f}, {0.3f, 1.2f, 0.3f}, 2);
    mesh.set_transform(glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.4f, 0.0f, 0.35f)),
                                   -0.3f, glm::vec3(0, 1, 0)));
    mesh.box({-0.3f, 0.0f, -0.3f}, {0.3f, 0.6f, 0.3f}, 2);
    mesh.reset_transform();
    builtin::set_views(scene,
                       {{"front", {0.0f, 1.0f, 3.9f}, {0.0f, 1.0f, 0.0f}, 39.3f},
                        {"corner", {0.8f, 1.7f, 0.95f}, {-0.4f, 0.4f, -0.6f}, 60.0f}},
                       1.0f);
    return scene;
}

Scene make_single_triangle_scene() {
    Scene scene;
    scene.name = "single_triangle";
    builtin::add_material(scene, "grey", glm::vec3(0.5f), 0.5f);
    MeshBuilder mesh(scene);
    const std::uint32_t a = mesh.add_vertex({-1, 0, 0}, {0, 0, 1}, {0, 0});
    const std::uint32_t b = mesh.add_vertex({1, 0, 0}, {0, 0, 1}, {1, 0});
    const std::uint32_t c = mesh.add_vertex({0, 1.5f, 0}, {0, 0, 1}, {0.5f, 1});
    mesh.add_triangle(a, b, c);
    builtin::set_views(scene,
                       {{"front", {0.0f, 0.75f, 3.0f}, {0.0f, 0.75f, 0.0f}, 45.0f},
                        {"oblique", {2.0f, 1.5f, 2.0f}, {0.0f, 0.5f, 0.0f}, 45.0f}},
                       1.0f);
    return scene;
}

Scene make_torus_scene() {
    Scene scene;
    scene.name = "torus";
    MeshBuilder mesh(scene);
    add_floor_and_light(scene, mesh, 3.0f, 3.0f);
    mesh.set_material(builtin::add_material(scene, "torus", {0.8f, 0.6f, 0.2f}, 0.4f, 1.0f));
    mesh.set_transform(glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0, 1.0f, 0)), 1.2f,
                                   glm::vec3(1, 0, 0)));
    mesh.torus(glm::vec3(0.0f), 0.7f, 0.25f, 128, 48);
    mesh.reset_transform();
    builtin::set_views(scene, {{"front", {0.0f, 1.4f, 3.5f}, {0.0f, 1.0f, 0.0f}, 45.0f},
                               {"through", {0.0f, 1.3f, 0.9f}, {0.0f, 0.7f, -1.0f}, 50.0f}});
    return scene;
}

Scene make_leaves_scene() {
    Scene scene;
    scene.name = "leaves";
    MeshBuilder mesh(scene);
    add_floor_and_light(scene, mesh, 2.0f, 2.5f);
    const int leaf = builtin::add_texture(scene, leaf_texture(128));
    mesh.set_material(builtin::add_material(scene, "leaf", glm::vec3(1.0f), 0.6f, 0.0f, leaf));
    SplitMix64 random(7);
    builtin::add_plant(mesh, random, {0.0f, 0.0f, 0.0f}, 1.5f, 400, 8);
    builtin::set_views(scene, {{"front", {0.0f, 1.2f, 2.8f}, {0.0f, 0.8f, 0.0f}, 45.0f},
                               {"top", {0.3f, 2.6f, 0.6f}, {0.0f, 0.6f, 0.0f}, 45.0f}});
    return scene;
}

Scene make_deep_scene() {
    // A geometric series of nested triangles, each 0.9 times the size of the one before, sharing a
    // corner at the origin: every SAH split peels off only the largest few, so the BVH is
    // very deep (useful for traversal stack-overflow tests). 0.9^400 ~ 5e-19 (squared ~ 3e-37, so
    // no cross product underflows) stays a normal fp32 number.
    Scene scene;
    scene.name = "deep";
    builtin::add_material(scene, "grey", glm::vec3(0.6f), 0.5f);
    MeshBuilder mesh(scene);
    float size = 1.0f;
    for (int k = 0; k < 400; ++k, size *= 0.9f) {
        const std::uint32_t a = mesh.add_vertex({0, 0, 0}, {0, 0, 1}, {0, 0});
        const std::uint32_t b = mesh.add_vertex({size, 0, 0.1f * size}, {0, 0, 1}, {1, 0});
        const std::uint32_t c = mesh.add_vertex({0, size, 0.2f * size}, {0, 0, 1}, {0, 1});
        mesh.add_triangle(a, b, c);
    }
    builtin::set_views(scene,
                       {{"front", {0.4f, 0.4f, 1.5f}, {0.3f, 0.3f, 0.0f}, 45.0f},
                        {"close", {0.05f, 0.05f, 0.3f}, {0.0f, 0.0f, 0.0f}, 45.0f}},
                       1.0f);
    return scene;
}

}  // namespace bvhsim::scene
