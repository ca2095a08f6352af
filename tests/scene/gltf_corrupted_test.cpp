// The glTF loader on files these tests corrupt themselves: every one is rejected with one
// line naming the file (or, for harmless byte flips, loads), never a crash or a hang.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bvhsim/scene/gltf_loader.h"
#include "bvhsim/scene/random.h"
#include "gltf_test_files.h"

namespace bvhsim::scene {
namespace {

GltfLoadOptions quiet() {
    GltfLoadOptions options;
    options.warn = [](const std::string&) {};
    return options;
}

/// Writes `contents` and expects load_gltf to throw one line containing the file and `reason`.
void expect_rejected(const std::string& test, const std::string& contents,
                     const std::string& reason, const char* extension = ".gltf") {
    const auto file = test::scratch_dir(test) / (std::string("file") + extension);
    test::write_file(file, contents);
    try {
        load_gltf(file, quiet());
        ADD_FAILURE() << test << ": loaded";
    } catch (const std::runtime_error& error) {
        const std::string message = error.what();
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        EXPECT_NE(message.find(file.string()), std::string::npos) << message;
        EXPECT_NE(message.find(reason), std::string::npos) << test << ": " << message;
    }
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

const std::string kGood = test::one_triangle_gltf(R"("mesh": 0)");

TEST(GltfCorrupted, TheUncorruptedFileLoads) {
    const auto file = test::scratch_dir("Uncorrupted") / "good.gltf";
    test::write_file(file, kGood);
    EXPECT_EQ(load_gltf(file, quiet()).triangle_count(), 1u);
}

TEST(GltfCorrupted, BrokenJson) {
    expect_rejected("BrokenJson", kGood.substr(0, kGood.size() / 2), "");
    expect_rejected("NotJson", "this is not json", "");
    expect_rejected("Empty", "", "");
}

TEST(GltfCorrupted, IndicesAndAccessorsOutOfRange) {
    expect_rejected("AccessorIndex", replace(kGood, R"("indices": 1)", R"("indices": 7)"),
                    "accessor");
    expect_rejected("BufferViewIndex",
                    replace(kGood, R"({"bufferView": 0,)", R"({"bufferView": 5,)"), "bufferView");
    expect_rejected(
        "AccessorPastView",
        replace(kGood, R"("count": 3, "type": "VEC3")", R"("count": 4, "type": "VEC3")"),
        "extends past");
    expect_rejected("ViewPastBuffer",
                    replace(kGood, R"("byteOffset": 36, "byteLength": 6)",
                            R"("byteOffset": 40, "byteLength": 6)"),
                    "");
    expect_rejected("MeshIndex", replace(kGood, R"("mesh": 0)", R"("mesh": 3)"), "mesh 3");
    expect_rejected("SceneNodeIndex", test::one_triangle_gltf(R"("mesh": 0)", "", "[4]"),
                    "node index 4");
    expect_rejected("MaterialIndex",
                    replace(kGood, R"("indices": 1})", R"("indices": 1, "material": 2})"),
                    "material 2");
}

TEST(GltfCorrupted, RecursiveNodeGraphs) {
    expect_rejected("OwnChild", test::one_triangle_gltf(R"("mesh": 0, "children": [0])"),
                    "recursive node graph");
    expect_rejected(
        "Cycle", test::one_triangle_gltf(R"("mesh": 0, "children": [1])", R"(, {"children": [0]})"),
        "recursive node graph");
    expect_rejected("TwoParents",
                    test::one_triangle_gltf(R"("children": [2])",
                                            R"(, {"children": [2]}, {"mesh": 0})", "[0, 1]"),
                    "more than one parent");
}

TEST(GltfCorrupted, NonFinitePositions) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float positions[9] = {0, 0, 0, nan, 0, 0, 0, 1, 0};
    expect_rejected("NaN", test::one_triangle_gltf(R"("mesh": 0)", "", "[0]", positions),
                    "non-finite position");
    expect_rejected("HugeScale", test::one_triangle_gltf(R"("mesh": 0, "scale": [1e300, 1, 1])"),
                    "non-finite");
}

TEST(GltfCorrupted, NoSceneAndNoTriangles) {
    expect_rejected("NoScene", R"({"asset": {"version": "2.0"}})", "no scene");
    expect_rejected("NoTriangles", replace(kGood, R"("mesh": 0)", R"("name": "empty")"),
                    "no triangles");
    expect_rejected("WrongType", replace(kGood, R"("scene": 0)", R"("scene": "zero")"), "");
}

std::string sample_glb() {
    const auto file = test::kAssimpGltfDir / "BoxTextured-glTF-Binary/BoxTextured.glb";
    return std::filesystem::exists(file) ? test::read_file(file) : std::string();
}

TEST(GltfCorrupted, TruncatedGlb) {
    const std::string glb = sample_glb();
    if (glb.empty()) GTEST_SKIP() << "assimp-testmodels is missing";
    for (std::size_t size : {std::size_t(4), std::size_t(12), std::size_t(19), std::size_t(100),
                             glb.size() / 2, glb.size() - 1})
        expect_rejected("TruncatedGlb" + std::to_string(size), glb.substr(0, size), "", ".glb");
}

TEST(GltfCorrupted, FlippedBytesNeverCrash) {
    const std::string glb = sample_glb();
    if (glb.empty()) GTEST_SKIP() << "assimp-testmodels is missing";
    const auto dir = test::scratch_dir("FlippedBytes");
    SplitMix64 random(99);
    int rejected = 0;
    for (int trial = 0; trial < 200; ++trial) {
        std::string bytes = glb;
        for (int flip = 0; flip < 4; ++flip)
            bytes[random.next() % bytes.size()] ^= static_cast<char>(1 + random.next() % 255);
        const auto file = dir / "flipped.glb";
        test::write_file(file, bytes);
        try {
            const Scene scene = load_gltf(file, quiet());
            EXPECT_NO_THROW(check_scene(scene));  // what loads is well-formed
        } catch (const std::runtime_error& error) {
            ++rejected;
            EXPECT_EQ(std::string(error.what()).find('\n'), std::string::npos);
        }
    }
    EXPECT_GT(rejected, 0);
}

}  // namespace
}  // namespace bvhsim::scene
