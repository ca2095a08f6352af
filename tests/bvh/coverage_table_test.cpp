// The coverage table (bvh/include/bvhsim/bvh/coverage_table.h, docs/bvh_formats.md "Coverage
// table"): the estimate on hand-built triangles (a full quad covers its face, two disjoint
// small triangles their area share within the raster's tolerance, an edge-on triangle
// nothing), the table of a built image (every box child and triangle has its entry; the same
// bits on any thread count; the validator recomputes it).
#include <gtest/gtest.h>

#include <stdexcept>

#include "bvh_layout.h"
#include "bvhsim/bvh/build_bvh.h"
#include "bvhsim/bvh/bvh_validator.h"
#include "bvhsim/bvh/coverage_table.h"
#include "bvhsim/scene/builtin_scenes.h"

namespace bvhsim::bvh {
namespace {

const BvhAabb kUnitCube{{0, 0, 0}, {1, 1, 1}};

TEST(CoverageTable, AFullQuadCoversItsFace) {
    // The quad z = 0.5 over the cube's x-y extent, as two triangles sharing the diagonal.
    const CoverageTriangle quad[2] = {{{{0, 0, 0.5f}, {1, 0, 0.5f}, {1, 1, 0.5f}}},
                                      {{{0, 0, 0.5f}, {1, 1, 0.5f}, {0, 1, 0.5f}}}};
    const auto c = face_coverage(quad, kUnitCube);
    EXPECT_EQ(c[2], 255) << "the z face: covered whole";
    EXPECT_EQ(c[0], 0) << "edge-on to x";
    EXPECT_EQ(c[1], 0) << "edge-on to y";
    // One of its triangles covers half (the diagonal's cells count for both).
    const auto half = face_coverage(std::span(quad, 1), kUnitCube);
    EXPECT_NEAR(half[2] / 255.0, 0.5, 1.0 / 16);
}

// Tolerance: point sampling at 16 x 16 cell centres; a triangle's share is off by at most about
// its perimeter times half a cell (per unit face side): 1/16 here.
TEST(CoverageTable, TwoDisjointSmallTrianglesCoverTheirAreaShare) {
    const CoverageTriangle two[2] = {
        {{{0.1f, 0.1f, 0.2f}, {0.4f, 0.1f, 0.2f}, {0.1f, 0.4f, 0.2f}}},
        {{{0.6f, 0.6f, 0.7f}, {0.9f, 0.6f, 0.7f}, {0.6f, 0.9f, 0.7f}}}};
    const auto c = face_coverage(two, kUnitCube);
    const double share = 2 * 0.5 * 0.3 * 0.3;  // 0.09 of the face
    EXPECT_NEAR(c[2] / 255.0, share, 1.0 / 16);
    EXPECT_GT(c[2], 0);
    EXPECT_EQ(c[0], 0);
    EXPECT_EQ(c[1], 0);
    // A triangle seen from the side of its box covers ~0 on the axis it is edge-on to.
    const CoverageTriangle tilted[1] = {{{{0, 0, 0}, {1, 0, 0.001f}, {0, 1, 0}}}};
    const auto t = face_coverage(tilted, kUnitCube);
    EXPECT_NEAR(t[2] / 255.0, 0.5, 1.0 / 16) << "half the z face";
    EXPECT_LE(t[0], 16);
    EXPECT_LE(t[1], 16);
}

TEST(CoverageTable, EveryChildOfABuiltImageHasItsEntryOnAnyThreadCount) {
    const scene::Scene scene = scene::find_builtin_scene("leaves")->generate();
    BuildConfig config;
    config.threads = 1;
    config.coverage_table = true;
    const BvhImage image = build_bvh(scene, config).image;
    ASSERT_EQ(image.coverage.size(), image.node_bytes() / 64 * BVH_COVERAGE_WORDS_PER_SLOT);
    EXPECT_EQ(coverage_table(image.words, image.node_bytes(), 3), image.coverage);
    // Entries have no bits above their three bytes; foliage covers some faces whole and many
    // in part.
    uint64_t boxes = 0, full = 0, partial = 0;
    for (uint32_t entry : image.coverage) {
        EXPECT_EQ(entry >> 24, 0u);
        for (int a = 0; a < 3; ++a) {
            const uint32_t byte = (entry >> (8 * a)) & 0xffu;
            full += byte == 255u;
            partial += byte > 0u && byte < 255u;
        }
        boxes += entry != 0u;
    }
    EXPECT_GT(boxes, 0u);
    EXPECT_GT(partial, 0u) << "foliage covers its boxes in part";
    EXPECT_GT(full, 0u);
}

// Only the coverage policy reads the table, so a build computes it only when asked (it takes
// longer than the build itself on large scenes); the nodes are the same either way.
TEST(CoverageTable, IsBuiltOnlyWhenAskedFor) {
    const scene::Scene scene = scene::find_builtin_scene("leaves")->generate();
    BuildConfig config;
    const BvhBuild plain = build_bvh(scene, config);
    EXPECT_TRUE(plain.image.coverage.empty());
    EXPECT_EQ(plain.coverage_seconds, 0.0);
    config.coverage_table = true;
    const BvhBuild with_table = build_bvh(scene, config);
    EXPECT_EQ(with_table.image.coverage.size(),
              with_table.image.node_bytes() / 64 * BVH_COVERAGE_WORDS_PER_SLOT);
    EXPECT_EQ(with_table.image.words, plain.image.words);
}

TEST(CoverageTable, TheValidatorRecomputesIt) {
    const scene::Scene scene = scene::find_builtin_scene("leaves")->generate();
    BuildConfig config;
    config.coverage_table = true;
    BvhImage image = build_bvh(scene, config).image;
    EXPECT_NO_THROW(check_node_image(image, &scene));
    image.coverage[image.coverage.size() / 2 + 1] ^= 0x10u;
    EXPECT_THROW(check_node_image(image, &scene), std::runtime_error);
    image.coverage.clear();  // an image without a table: nothing to check
    EXPECT_NO_THROW(check_node_image(image, &scene));
}

}  // namespace
}  // namespace bvhsim::bvh
