// Tests of the glTF loader (scene/src/gltf_*.cpp) on Debian's assimp-testmodels files and
// on small files written here.
#include <gtest/gtest.h>

#include <cmath>

#include "bvhsim/bvh/build_bvh.h"
#include "bvhsim/bvh/bvh_validator.h"
#include "bvhsim/scene/gltf_loader.h"
#include "bvhsim/scene/scene_source.h"
#include "gltf_test_files.h"

namespace bvhsim::scene {
namespace {

using test::kAssimpGltfDir;

#define SKIP_WITHOUT_ASSIMP_MODELS()                    \
    if (!std::filesystem::is_directory(kAssimpGltfDir)) \
    GTEST_SKIP() << kAssimpGltfDir << " is missing (Debian package assimp-testmodels)"

Scene load_quietly(const std::filesystem::path& file,
                   std::vector<std::string>* warnings = nullptr) {
    GltfLoadOptions options;
    options.warn = [&](const std::string& w) {
        if (warnings) warnings->push_back(w);
    };
    return load_gltf(file, options);
}

TEST(GltfLoader, WellFormedAssimpFilesLoadBuildAndValidate) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    const char* files[] = {"2CylinderEngine-glTF-Binary/2CylinderEngine.glb",
                           "BoxBadNormals-glTF-Binary/BoxBadNormals.glb",
                           "BoxTexcoords-glTF/boxTexcoords.gltf",
                           "BoxTextured-glTF-Binary/BoxTextured.glb",
                           "BoxTextured-glTF-Embedded/BoxTextured.gltf",
                           "BoxTextured-glTF/BoxTextured.gltf",
                           "BoxTextured-glTF-pbrSpecularGlossiness/BoxTextured.gltf",
                           "BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf",
                           "ClearCoat-glTF/ClearCoatTest.gltf",
                           "cameras/Cameras.gltf",
                           "glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf",
                           "issue_3269/texcoord_crash.gltf",
                           "simple_skin/simple_skin.gltf",
                           "textureTransform/TextureTransformTest.gltf",
                           "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_06.gltf"};
    for (const char* name : files) {
        SCOPED_TRACE(name);
        const Scene scene = load_quietly(kAssimpGltfDir / name);
        EXPECT_GT(scene.triangle_count(), 0u);
        EXPECT_NO_THROW(check_scene(scene));
        const bvh::BvhBuild build = bvh::build_bvh(scene, {});
        EXPECT_NO_THROW(bvh::check_node_image(build.image, &scene));
    }
}

TEST(GltfLoader, MalformedAssimpFilesAreRejectedWithOneLineNamingTheFile) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    const std::pair<const char*, const char*> files[] = {
        {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "non-finite position"},
        {"IncorrectVertexArrays/Cube.gltf", "not a multiple of 3"},
        {"IndexOutOfRange/AllIndicesOutOfRange.gltf", "out of range"},
        {"IndexOutOfRange/IndexOutOfRange.gltf", "out of range"},
        {"MissingBin/BoxTextured.gltf", "not found"},
        {"RecursiveNodes/RecursiveNodes.gltf", "recursive node graph"},
        {"SchemaFailures/sceneWrongType.gltf", ""},
        {"TestNoRootNode/NoScene.gltf", "no scene"},
        {"TestNoRootNode/SceneWithoutNodes.gltf", "no triangles"},
        {"draco/2CylinderEngine.gltf", "bufferView"},
        {"wrongTypes/badArray.gltf", "wrong type"},
        {"wrongTypes/badExtension.gltf", "wrong type"},
        {"wrongTypes/badNumber.gltf", "wrong type"},
        {"wrongTypes/badObject.gltf", "wrong type"},
        {"wrongTypes/badString.gltf", "wrong type"},
        {"wrongTypes/badUint.gltf", "wrong type"},
        {"glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_00.gltf", "no triangles"}};
    for (const auto& [name, reason] : files) {
        SCOPED_TRACE(name);
        try {
            load_quietly(kAssimpGltfDir / name);
            ADD_FAILURE() << "loaded a malformed file";
        } catch (const std::runtime_error& error) {
            const std::string message = error.what();
            EXPECT_EQ(message.find('\n'), std::string::npos) << message;
            EXPECT_NE(message.find((kAssimpGltfDir / name).string()), std::string::npos) << message;
            EXPECT_NE(message.find(reason), std::string::npos) << message;
        }
    }
}

TEST(GltfLoader, TexturesDecodeThroughOpenImageIO) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    for (const char* name :
         {"BoxTextured-glTF/BoxTextured.gltf", "BoxTextured-glTF-Binary/BoxTextured.glb"}) {
        SCOPED_TRACE(name);
        const Scene scene = load_quietly(kAssimpGltfDir / name);
        ASSERT_EQ(scene.textures.size(), 1u);
        EXPECT_GT(scene.textures[0].width, 0);
        EXPECT_EQ(scene.textures[0].rgba8.size(),
                  std::size_t(scene.textures[0].width) * scene.textures[0].height * 4);
        EXPECT_EQ(scene.materials[scene.triangle_materials[0]].base_color_texture, 0);
        // UVs are present (not all zero).
        bool any_uv = false;
        for (const glm::vec2 uv : scene.uvs) any_uv = any_uv || uv != glm::vec2(0.0f);
        EXPECT_TRUE(any_uv);
    }
}

TEST(GltfLoader, NonTriangleModesAreSkippedWithAWarning) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    std::vector<std::string> warnings;
    EXPECT_THROW(
        load_quietly(
            kAssimpGltfDir / "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_01.gltf",
            &warnings),
        std::runtime_error);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("not TRIANGLES"), std::string::npos);
}

TEST(GltfLoader, FirstCameraIsUsed) {
    SKIP_WITHOUT_ASSIMP_MODELS();
    const Scene scene = load_quietly(kAssimpGltfDir / "cameras/Cameras.gltf");
    // Camera 0 (perspective, yfov 0.7, aspect 1) on node 1 at (0.5, 0.5, 3), looking down -Z.
    EXPECT_NEAR(scene.camera.vertical_fov_degrees, glm::degrees(0.7f), 1e-3f);
    EXPECT_EQ(scene.camera.aspect, 1.0f);
    EXPECT_EQ(scene.camera.position, glm::vec3(0.5f, 0.5f, 3.0f));
    EXPECT_EQ(scene.camera.look_direction, glm::vec3(0.0f, 0.0f, -1.0f));
    EXPECT_EQ(scene.camera.up, glm::vec3(0.0f, 1.0f, 0.0f));
}

TEST(GltfLoader, NodeMatrixIsApplied) {
    const auto dir = test::scratch_dir("NodeMatrixIsApplied");
    // Column-major: scale x by 2, then translate by (10, 20, 30).
    test::write_file(
        dir / "matrix.gltf",
        test::one_triangle_gltf(R"("mesh": 0, "matrix": [2,0,0,0, 0,1,0,0, 0,0,1,0, 10,20,30,1])"));
    const Scene scene = load_quietly(dir / "matrix.gltf");
    ASSERT_EQ(scene.triangle_count(), 1u);
    EXPECT_EQ(scene.vertex(0, 0), glm::vec3(10, 20, 30));
    EXPECT_EQ(scene.vertex(0, 1), glm::vec3(12, 20, 30));
    EXPECT_EQ(scene.vertex(0, 2), glm::vec3(10, 21, 30));
}

TEST(GltfLoader, TrsTransformsComposeDownTheHierarchy) {
    const auto dir = test::scratch_dir("TrsTransformsCompose");
    // Node 0 translates by (0, 5, 0) and has child 1, which rotates 90 degrees about z and
    // carries the mesh: (1, 0, 0) -> (0, 1, 0) -> (0, 6, 0).
    test::write_file(
        dir / "trs.gltf",
        test::one_triangle_gltf(R"("translation": [0, 5, 0], "children": [1])",
                                R"(, {"mesh": 0, "rotation": [0, 0, 0.70710678, 0.70710678]})"));
    const Scene scene = load_quietly(dir / "trs.gltf");
    ASSERT_EQ(scene.triangle_count(), 1u);
    EXPECT_NEAR(scene.vertex(0, 1).x, 0.0f, 1e-6f);
    EXPECT_NEAR(scene.vertex(0, 1).y, 6.0f, 1e-6f);
    EXPECT_NEAR(scene.vertex(0, 2).x, -1.0f, 1e-6f);
    EXPECT_NEAR(scene.vertex(0, 2).y, 5.0f, 1e-6f);
    // No camera in the file: the default one looks at the scene.
    EXPECT_GT(glm::dot(glm::normalize(scene_bounds(scene).center() - scene.camera.position),
                       scene.camera.look_direction),
              0.999f);
}

TEST(GltfLoader, SceneSourceLoadsFilesByPath) {
    const auto dir = test::scratch_dir("SceneSourceLoadsFiles");
    test::write_file(dir / "one.gltf", test::one_triangle_gltf(R"("mesh": 0)"));
    EXPECT_EQ(load_scene((dir / "one.gltf").string()).triangle_count(), 1u);
    EXPECT_THROW(load_scene((dir / "missing.gltf").string()), std::invalid_argument);
}

}  // namespace
}  // namespace bvhsim::scene
