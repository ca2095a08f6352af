// Tests of the built-in procedural scenes (scene/src/builtin_*.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "bvhsim/scene/builtin_scenes.h"
#include "bvhsim/scene/scene_source.h"

namespace bvhsim::scene {
namespace {

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

TEST(BuiltinScenes, EverySmallSceneIsWellFormedAndHasACamera) {
    for (const BuiltinScene& builtin : builtin_scenes()) {
        if (builtin.large) continue;
        SCOPED_TRACE(std::string(builtin.name));
        const Scene scene = builtin.generate();
        EXPECT_NO_THROW(check_scene(scene));
        EXPECT_EQ(scene.name, builtin.name);
        EXPECT_GT(scene.triangle_count(), 0u);
        EXPECT_TRUE(finite(scene.camera.position));
        EXPECT_NEAR(glm::length(scene.camera.look_direction), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(scene.camera.look_direction, scene.camera.up), 0.0f, 1e-5f);
        EXPECT_GT(scene.camera.vertical_fov_degrees, 0.0f);
    }
}

TEST(BuiltinScenes, EverySceneHasTwoNamedViewsAndTheFirstIsItsCamera) {
    for (const BuiltinScene& builtin : builtin_scenes()) {
        if (builtin.large) continue;  // the courtyard and city: test_traversal_large
        SCOPED_TRACE(std::string(builtin.name));
        const Scene scene = builtin.generate();
        ASSERT_GE(scene.views.size(), 2u);
        for (std::size_t a = 0; a < scene.views.size(); ++a)
            for (std::size_t b = a + 1; b < scene.views.size(); ++b)
                EXPECT_NE(scene.views[a].name, scene.views[b].name);
        const Camera first = camera_of(scene.views.front(), scene.camera.aspect);
        EXPECT_EQ(first.position, scene.camera.position);
        EXPECT_EQ(first.look_direction, scene.camera.look_direction);
        EXPECT_EQ(first.vertical_fov_degrees, scene.camera.vertical_fov_degrees);
    }
}

TEST(BuiltinScenes, GenerationIsDeterministic) {
    for (const BuiltinScene& builtin : builtin_scenes()) {
        if (builtin.large) continue;
        SCOPED_TRACE(std::string(builtin.name));
        EXPECT_EQ(scene_fingerprint(builtin.generate()), scene_fingerprint(builtin.generate()));
    }
}

TEST(BuiltinScenes, LoftHasWhatTheLodMethodIsSensitiveTo) {
    const Scene loft = load_scene("loft");
    EXPECT_GE(loft.triangle_count(), 500'000u);
    EXPECT_LE(loft.triangle_count(), 2'000'000u);
    std::size_t emissive = 0;
    for (std::size_t t = 0; t < loft.triangle_count(); ++t)
        emissive += loft.triangle_is_emissive(t);
    EXPECT_GT(emissive, 0u);              // the ceiling area light
    EXPECT_LT(emissive, 16u);             // ... and nothing else
    EXPECT_GE(loft.textures.size(), 4u);  // procedural textures
    bool mirror = false;
    int textured = 0;
    for (const Material& m : loft.materials) {
        mirror = mirror || (m.metallic == 1.0f && m.roughness <= 0.05f);
        textured += m.base_color_texture >= 0;
    }
    EXPECT_TRUE(mirror);
    EXPECT_GE(textured, 4);
    for (const Texture& t : loft.textures)
        EXPECT_EQ(t.rgba8.size(), std::size_t(t.width) * t.height * 4);
}

TEST(BuiltinScenes, SingleTriangleAndDeepScenes) {
    EXPECT_EQ(load_scene("single_triangle").triangle_count(), 1u);
    const Scene deep = load_scene("deep");
    EXPECT_EQ(deep.triangle_count(), 400u);  // no triangle of the series underflows to zero area
}

TEST(SceneSource, UnknownNameIsAnInvalidArgumentNamingIt) {
    try {
        load_scene("no_such_scene");
        FAIL() << "expected an exception";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("no_such_scene"), std::string::npos);
        EXPECT_NE(std::string(error.what()).find("loft"), std::string::npos);
        EXPECT_NE(std::string(error.what()).find("courtyard"), std::string::npos);
    }
}

TEST(Scene, CheckSceneRejectsBrokenInvariants) {
    Scene scene = load_scene("single_triangle");
    Scene bad_index = scene;
    bad_index.triangles[0].c = 99;
    EXPECT_THROW(check_scene(bad_index), std::runtime_error);
    Scene nan_position = scene;
    nan_position.positions[0].x = std::nanf("");
    EXPECT_THROW(check_scene(nan_position), std::runtime_error);
    Scene bad_material = scene;
    bad_material.triangle_materials[0] = 7;
    EXPECT_THROW(check_scene(bad_material), std::runtime_error);
}

TEST(Scene, DefaultCameraFramesTheBounds) {
    Bounds bounds;
    bounds.extend({-1, -1, -1});
    bounds.extend({1, 1, 1});
    const Camera camera = default_camera(bounds, 45.0f, 1.0f);
    const glm::vec3 to_center = glm::normalize(-camera.position);
    EXPECT_GT(glm::dot(to_center, camera.look_direction), 0.9999f);
    // The bounding sphere (radius sqrt 3) fits the field of view.
    EXPECT_GE(glm::length(camera.position),
              std::sqrt(3.0f) / std::sin(glm::radians(22.5f)) - 1e-4f);
}

}  // namespace
}  // namespace bvhsim::scene
