// Cameras of a scene (scene/include/bvhsim/scene/scene.h): every glTF camera kept in node order,
// the framing of a file without a camera, and look-at cameras.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bvhsim/scene/gltf_loader.h"
#include "bvhsim/scene/scene.h"
#include "gltf_test_files.h"

namespace bvhsim::scene {
namespace {

Scene load_quietly(const std::filesystem::path& file) {
    GltfLoadOptions options;
    options.warn = [](const std::string&) {};
    return load_gltf(file, options);
}

/// Image-plane coordinates of `p` as traversal::camera_rays spans them: [-1, 1] across the image.
glm::vec2 project(const Camera& camera, float aspect, glm::vec3 p) {
    const glm::vec3 forward = camera.look_direction;
    const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
    const glm::vec3 up = glm::cross(right, forward);
    const float tan_half = std::tan(glm::radians(camera.vertical_fov_degrees) * 0.5f);
    const glm::vec3 d = p - camera.position;
    const float depth = glm::dot(d, forward);
    return {glm::dot(d, right) / (depth * tan_half * aspect), glm::dot(d, up) / (depth * tan_half)};
}

TEST(GltfCameras, EveryPerspectiveCameraIsKeptInNodeOrder) {
    const auto dir = test::scratch_dir("EveryCameraIsKept");
    // Node 0: the mesh; node 1: camera 1 at (0, 0, 4); node 2: camera 0 at (3, 0, 0) turned
    // 90 degrees about +Y (looking down -X); node 3: an orthographic camera (skipped).
    const std::string cameras = R"(, {"camera": 1, "translation": [0, 0, 4]},
 {"camera": 0, "translation": [3, 0, 0], "rotation": [0, 0.70710678, 0, 0.70710678]},
 {"camera": 2}], "cameras": [
 {"type": "perspective", "perspective": {"yfov": 0.5, "znear": 0.1}},
 {"type": "perspective", "perspective": {"yfov": 0.9, "aspectRatio": 2.0, "znear": 0.1}},
 {"type": "orthographic", "orthographic": {"xmag": 1, "ymag": 1, "znear": 0.1, "zfar": 10}})";
    // one_triangle_gltf's "]" after the extra nodes closes the cameras array opened here.
    test::write_file(dir / "cameras.gltf",
                     test::one_triangle_gltf(R"("mesh": 0)", cameras, "[0, 1, 2, 3]"));
    const Scene scene = load_quietly(dir / "cameras.gltf");
    ASSERT_EQ(scene.file_cameras.size(), 2u);
    EXPECT_EQ(scene.file_cameras[0].position, glm::vec3(0, 0, 4));
    EXPECT_NEAR(scene.file_cameras[0].vertical_fov_degrees, glm::degrees(0.9f), 1e-3f);
    EXPECT_EQ(scene.file_cameras[0].aspect, 2.0f);
    EXPECT_NEAR(scene.file_cameras[1].position.x, 3.0f, 1e-6f);
    EXPECT_NEAR(scene.file_cameras[1].look_direction.x, -1.0f, 1e-6f);
    EXPECT_NEAR(scene.file_cameras[1].vertical_fov_degrees, glm::degrees(0.5f), 1e-3f);
    EXPECT_EQ(scene.camera.position, scene.file_cameras[0].position);
}

TEST(Framing, TheProjectedBoundsFillTheImage) {
    Bounds bounds;  // a long, flat box off the origin
    bounds.extend({2.0f, -0.5f, -1.0f});
    bounds.extend({12.0f, 0.5f, 1.0f});
    for (const float aspect : {16.0f / 9.0f, 1.0f, 0.5f}) {
        SCOPED_TRACE(aspect);
        const Camera camera = framing_camera(bounds, 45.0f, aspect);
        float reach_x = 0.0f, reach_y = 0.0f;
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 p(corner & 1 ? bounds.max.x : bounds.min.x,
                              corner & 2 ? bounds.max.y : bounds.min.y,
                              corner & 4 ? bounds.max.z : bounds.min.z);
            const glm::vec2 image = project(camera, aspect, p);
            reach_x = std::max(reach_x, std::abs(image.x));
            reach_y = std::max(reach_y, std::abs(image.y));
        }
        EXPECT_LE(reach_x, 1.0f + 1e-4f);
        EXPECT_LE(reach_y, 1.0f + 1e-4f);
        EXPECT_GE(std::max(reach_x, reach_y), 0.999f) << "touches an edge: fills the image";
        // Never farther than the bounding-sphere framing it replaces, and in a wide image
        // much closer (the sphere leaves most of a wide image empty).
        const float sphere =
            glm::length(default_camera(bounds, 45.0f, aspect).position - bounds.center());
        const float fitted = glm::length(camera.position - bounds.center());
        EXPECT_LE(fitted, sphere);
        if (aspect > 1.0f) {
            EXPECT_GT(sphere, 1.2f * fitted);
        }
    }
}

TEST(Framing, AFileWithoutACameraIsFramed) {
    const auto dir = test::scratch_dir("FileWithoutCamera");
    test::write_file(dir / "one.gltf", test::one_triangle_gltf(R"("mesh": 0)"));
    const Scene scene = load_quietly(dir / "one.gltf");
    EXPECT_TRUE(scene.file_cameras.empty());
    const Camera expected = framing_camera(scene_bounds(scene));
    EXPECT_EQ(scene.camera.position, expected.position);
    EXPECT_EQ(scene.camera.look_direction, expected.look_direction);
}

TEST(LookAt, StraightDownAndAlongAnAxisAreWellFormed) {
    for (const glm::vec3 target : {glm::vec3(0, -5, 0), glm::vec3(0, 5, 0), glm::vec3(3, 0, 0)}) {
        const Camera camera = look_at_camera(glm::vec3(0.0f), target, 50.0f);
        EXPECT_NEAR(glm::length(camera.look_direction), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::length(camera.up), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::dot(camera.up, camera.look_direction), 0.0f, 1e-6f);
    }
    const View view{"v", {1, 2, 3}, {1, 2, 0}, 30.0f};
    const Camera camera = camera_of(view, 2.0f);
    EXPECT_EQ(camera.position, view.eye);
    EXPECT_EQ(camera.look_direction, glm::vec3(0, 0, -1));
    EXPECT_EQ(camera.vertical_fov_degrees, 30.0f);
    EXPECT_EQ(camera.aspect, 2.0f);
}

}  // namespace
}  // namespace bvhsim::scene
