// View requests (bvhsim/scene/view_request.h): parsing, errors, and the camera each gives.
#include <gtest/gtest.h>

#include <cmath>

#include <stdexcept>

#include "bvhsim/scene/builtin_scenes.h"
#include "bvhsim/scene/view_request.h"

namespace bvhsim::scene {
namespace {

TEST(CameraSpec, ParsesEyeTargetAndFieldOfView) {
    const CameraSpec spec = parse_camera_spec("1,2,3,4,5.5,-6,35");
    EXPECT_FALSE(spec.gltf);
    EXPECT_EQ(spec.view.name, "camera");
    EXPECT_EQ(spec.view.eye, glm::vec3(1, 2, 3));
    EXPECT_EQ(spec.view.target, glm::vec3(4, 5.5f, -6));
    EXPECT_EQ(spec.view.fov_degrees, 35.0f);
    const CameraSpec gltf = parse_camera_spec("gltf:3");
    EXPECT_TRUE(gltf.gltf);
    EXPECT_EQ(gltf.gltf_index, 3);
}

TEST(CameraSpec, BadValuesAreOneLineErrors) {
    for (const char* text :
         {"", "1,2,3", "1,2,3,4,5,6,7,8", "1,2,3,1,2,3,45", "0,0,0,0,0,1,0", "0,0,0,0,0,1,180",
          "0,0,0,0,0,1,-5", "0,0,0,0,0,1,nan", "nan,0,0,0,0,1,45", "0,0,0,0,0,inf,45",
          "0,0,0,0,0,1,45x", "0,,0,0,0,1,45", "gltf:", "gltf:-1", "gltf:x", "gltf:1.5",
          "-3e38,0,0,3e38,0,0,45"}) {
        SCOPED_TRACE(text);
        try {
            parse_camera_spec(text);
            ADD_FAILURE() << "accepted";
        } catch (const std::invalid_argument& error) {
            EXPECT_EQ(std::string(error.what()).find('\n'), std::string::npos);
            EXPECT_NE(std::string(error.what()).find("--camera"), std::string::npos);
        }
    }
}

TEST(ApplyView, NamedViewsAndTheDefault) {
    Scene cornell = find_builtin_scene("cornell")->generate();
    const View first = apply_view(cornell, {}, 1.0f);
    EXPECT_EQ(first.name, cornell.views.front().name);
    const View corner = apply_view(cornell, {"corner", ""}, 2.0f);
    EXPECT_EQ(corner.name, "corner");
    EXPECT_EQ(cornell.camera.position, corner.eye);
    EXPECT_NEAR(glm::dot(cornell.camera.look_direction, glm::normalize(corner.target - corner.eye)),
                1.0f, 1e-6f);
    EXPECT_EQ(cornell.camera.aspect, 2.0f);
    try {
        apply_view(cornell, {"nope", ""}, 1.0f);
        ADD_FAILURE() << "accepted an unknown view";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("corner"), std::string::npos) << "lists views";
    }
    EXPECT_THROW(apply_view(cornell, {"", "gltf:0"}, 1.0f), std::invalid_argument)
        << "no glTF cameras";
}

TEST(ApplyView, LettersNameTheScenesViewsInOrder) {
    Scene cornell = find_builtin_scene("cornell")->generate();
    ASSERT_GE(cornell.views.size(), 2u);
    EXPECT_EQ(apply_view(cornell, {"A", ""}, 1.0f).name, cornell.views[0].name);
    EXPECT_EQ(apply_view(cornell, {"B", ""}, 1.0f).name, cornell.views[1].name);
    EXPECT_EQ(cornell.camera.position, cornell.views[1].eye);
    const std::string past(1, static_cast<char>('A' + cornell.views.size()));
    EXPECT_THROW(apply_view(cornell, {past, ""}, 1.0f), std::invalid_argument) << "no such view";
    EXPECT_THROW(apply_view(cornell, {"a", ""}, 1.0f), std::invalid_argument) << "capitals only";
}

TEST(ApplyView, ExplicitAndGltfCameras) {
    Scene scene = find_builtin_scene("single_triangle")->generate();
    const View view = apply_view(scene, {"", "0,1,5,0,1,0,40"}, 1.5f);
    EXPECT_EQ(view.name, "camera");
    EXPECT_EQ(view.eye, glm::vec3(0, 1, 5));
    EXPECT_EQ(view.target, glm::vec3(0, 1, 0));
    EXPECT_EQ(view.fov_degrees, 40.0f);
    EXPECT_EQ(scene.camera.position, glm::vec3(0, 1, 5));
    EXPECT_EQ(scene.camera.vertical_fov_degrees, 40.0f);

    Camera second;
    second.position = {7, 8, 9};
    second.vertical_fov_degrees = 20.0f;
    scene.file_cameras = {Camera{}, second};
    const View gltf = apply_view(scene, {"", "gltf:1"}, 1.0f);
    EXPECT_EQ(gltf.name, "gltf:1");
    EXPECT_EQ(gltf.eye, second.position);
    EXPECT_EQ(scene.camera.position, second.position);
    EXPECT_EQ(gltf.fov_degrees, 20.0f);
    EXPECT_THROW(apply_view(scene, {"", "gltf:2"}, 1.0f), std::invalid_argument);
}

}  // namespace
}  // namespace bvhsim::scene
