// Tests of the amdvlk preset's builder rules (docs/bvh_formats.md): rotated triangle pairs
// (a quad's own two triangles pair only by rotating one, and the node stores each triangle
// with the rotation its ID byte names) and the dense collapse (fills box nodes).
#include <gtest/gtest.h>

#include "bvh_layout.h"
#include "bvhsim/bvh/build_bvh.h"
#include "bvhsim/bvh/bvh_statistics.h"
#include "bvhsim/bvh/bvh_validator.h"
#include "bvhsim/scene/scene.h"

namespace bvhsim::bvh {
namespace {

// Quads as a MeshBuilder writes them: (p0, p1, p2) and (p0, p2, p3), sharing p0-p2; the quads
// `gap` apart along x, so no two quads share an edge.
scene::Scene quads(int count, float gap) {
    scene::Scene scene;
    scene.materials.push_back({});
    for (int q = 0; q < count; ++q) {
        const float x = gap * static_cast<float>(q);
        const auto first = static_cast<std::uint32_t>(scene.positions.size());
        for (glm::vec3 p : {glm::vec3(x, 0, 0), glm::vec3(x + 1, 0, 0), glm::vec3(x + 1, 1, 0),
                            glm::vec3(x, 1, 0)}) {
            scene.positions.push_back(p);
            scene.normals.push_back({0, 0, 1});
            scene.uvs.push_back({0, 0});
        }
        scene.triangles.push_back({first, first + 1, first + 2});
        scene.triangles.push_back({first, first + 2, first + 3});
        scene.triangle_materials.insert(scene.triangle_materials.end(), 2, 0u);
    }
    return scene;
}

BvhImage build(const scene::Scene& scene, const NodeFormat& format) {
    BuildConfig config;
    config.format = format;
    BvhImage image = build_bvh(scene, config).image;
    check_node_image(image, &scene);
    return image;
}

BvhStatistics stats(const BvhImage& image) {
    return measure_bvh(image.words, {}, image.range_table_offset);
}

TEST(RotatedPairs, AQuadsOwnTrianglesPairOnlyRotated) {
    const scene::Scene scene = quads(4, 3.0f);
    NodeFormat unrotated, rotated;
    unrotated.triangle_pairs = rotated.triangle_pairs = true;
    rotated.rotated_pairs = true;
    EXPECT_EQ(stats(build(scene, unrotated)).paired_nodes, 0u);
    const BvhImage image = build(scene, rotated);
    EXPECT_EQ(stats(image).paired_nodes, 4u);
    EXPECT_EQ(stats(image).triangle_nodes, 4u);
}

TEST(RotatedPairs, IdBytesNameRotationsThatTheValidatorChecks) {
    const scene::Scene scene = quads(1, 3.0f);
    NodeFormat rotated;
    rotated.triangle_pairs = rotated.rotated_pairs = true;
    BvhImage image = build(scene, rotated);
    // The root box holds the pair in one slot, by its triangle 1 (gpurt's pointer to a pair).
    const std::uint32_t child = image.words[0];
    ASSERT_TRUE(bvh_is_pair_pointer(child));
    EXPECT_EQ(image.words[1], BVH_INVALID_NODE);
    const std::uint64_t id_word = bvh_node_byte_offset(child) / 4 + BVH_TRIANGLE_ID_WORD;
    const std::uint32_t id = image.words[id_word];
    // (p0, p1, p2) as type 0 rotated by 1 stores (p1, p2, p0): V1-V2 = p2-p0, the shared edge.
    // (p0, p2, p3) as type 1 rotated by 1 stores (V1, V3, V2) = (p2, p3, p0). Both ID bytes
    // are rotation 1's: 4 (I from the weight of the stored vertex 0, J from vertex 1).
    EXPECT_EQ(id, 0x0404u);
    ValidationOptions options;
    options.scene = &scene;
    options.triangle_order = image.triangle_order;
    // Another rotation's byte no longer matches the stored vertices.
    image.words[id_word] = 0x0402u;
    ValidationReport report = validate_node_image(image.words, image.emissive, options);
    EXPECT_FALSE(report.ok());
    EXPECT_NE(report.summary().find("differs from scene triangle"), std::string::npos)
        << report.summary();
    // A byte that is no rotation's swizzle at all.
    image.words[id_word] = 0x0405u;
    report = validate_node_image(image.words, image.emissive, options);
    EXPECT_NE(report.summary().find("not a rotation's swizzle"), std::string::npos)
        << report.summary();
}

// Eight triangles in a row: the binned SAH splits them 4 / 4, 2 / 2. The widest collapse fills
// the root with four two-triangle subtrees, each its own box (5 boxes); the dense collapse
// takes the two four-triangle subtrees, each a full box (3 boxes).
TEST(DenseCollapse, FillsBoxesWhereTheWidestLeavesTwoTriangleBoxes) {
    const scene::Scene scene = quads(4, 3.0f);
    NodeFormat widest, dense;
    dense.collapse = WideCollapse::kDense;
    const BvhStatistics w = stats(build(scene, widest));
    const BvhStatistics d = stats(build(scene, dense));
    EXPECT_EQ(w.box32_nodes, 5u);
    EXPECT_EQ(d.box32_nodes, 3u);
    EXPECT_EQ(d.triangles, 8u);
    EXPECT_LT(d.node_bytes, w.node_bytes);
}

TEST(DenseCollapse, NamesRoundTripAndBadNamesAreRefused) {
    NodeFormat format;
    format.box16 = Box16Mode::kAll;
    format.triangle_pairs = format.rotated_pairs = true;
    format.collapse = WideCollapse::kDense;
    EXPECT_EQ(format_name(format), "box16=all,pairs=rotated,collapse=dense");
    EXPECT_EQ(parse_format_name(format_name(format)), format);
    EXPECT_FALSE(parse_format_name("box16=all,pairs=rotated,collapse=tight"));
    EXPECT_FALSE(parse_format_name("box16=all,pairs=twisted"));
    // Names written before the collapse existed keep their meaning (the widest collapse).
    const auto old = parse_format_name("box16=leaf,pairs=on");
    ASSERT_TRUE(old);
    EXPECT_EQ(old->collapse, WideCollapse::kWidest);
    EXPECT_FALSE(old->rotated_pairs);
}

}  // namespace
}  // namespace bvhsim::bvh
