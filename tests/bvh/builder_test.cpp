// Tests of the binned SAH builder (bvh/src/binned_sah_builder.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "bvhsim/bvh/build_bvh.h"
#include "bvhsim/bvh/bvh_validator.h"
#include "bvhsim/scene/scene_source.h"

namespace bvhsim::bvh {
namespace {

BuildConfig with_threads(int threads) {
    BuildConfig config;
    config.threads = threads;
    config.parallel_threshold = 256;  // hand work around even in small scenes
    return config;
}

TEST(BinnedSahBuilder, SameImageForEveryThreadCount) {
    for (const char* name : {"cornell", "leaves", "loft"}) {
        SCOPED_TRACE(name);
        const scene::Scene scene = scene::load_scene(name);
        const BvhBuild reference = build_bvh(scene, with_threads(1));
        for (int threads : {2, 3, 8}) {
            const BvhBuild build = build_bvh(scene, with_threads(threads));
            EXPECT_EQ(build.image.words, reference.image.words) << threads << " threads";
            EXPECT_EQ(build.image.triangle_order, reference.image.triangle_order);
        }
    }
}

TEST(BinnedSahBuilder, BinaryTreeRangesAreContiguousAndOrderIsAPermutation) {
    const scene::Scene scene = scene::load_scene("torus");
    const BinaryBvh bvh = build_binned_sah(triangle_boxes(scene), with_threads(2));
    const std::size_t n = scene.triangle_count();
    ASSERT_EQ(bvh.nodes.size(), 2 * n - 1);
    EXPECT_EQ(bvh.nodes[0].first, 0u);
    EXPECT_EQ(bvh.nodes[0].count, n);
    for (const BinaryNode& node : bvh.nodes) {
        if (node.is_leaf()) continue;
        const BinaryNode& left = bvh.nodes[node.left_child];
        const BinaryNode& right = bvh.nodes[node.left_child + 1];
        EXPECT_EQ(left.first, node.first);
        EXPECT_EQ(right.first, left.first + left.count);
        EXPECT_EQ(left.count + right.count, node.count);
    }
    std::vector<std::uint32_t> sorted = bvh.triangle_order;
    std::sort(sorted.begin(), sorted.end());
    std::vector<std::uint32_t> identity(n);
    std::iota(identity.begin(), identity.end(), 0u);
    EXPECT_EQ(sorted, identity);
}

// build_bvh reads the boxes straight from the scene: the same tree as over the box array.
TEST(BinnedSahBuilder, BuildFromTheSceneEqualsBuildFromItsBoxes) {
    for (const char* name : {"cornell", "leaves", "torus"}) {
        SCOPED_TRACE(name);
        const scene::Scene scene = scene::load_scene(name);
        for (int bins : {2, 16, 64}) {
            BuildConfig config = with_threads(2);
            config.bins = bins;
            const BinaryBvh from_boxes = build_binned_sah(triangle_boxes(scene), config);
            const BinaryBvh from_scene = build_scene_binned_sah(scene, config);
            EXPECT_EQ(from_scene.triangle_order, from_boxes.triangle_order) << bins;
            ASSERT_EQ(from_scene.nodes.size(), from_boxes.nodes.size());
            for (std::size_t i = 0; i < from_boxes.nodes.size(); ++i) {
                const BinaryNode& a = from_scene.nodes[i];
                const BinaryNode& b = from_boxes.nodes[i];
                ASSERT_TRUE(a.bounds.lo == b.bounds.lo && a.bounds.hi == b.bounds.hi &&
                            a.first == b.first && a.count == b.count &&
                            a.left_child == b.left_child)
                    << "node " << i << ", " << bins << " bins";
            }
        }
    }
}

TEST(BinnedSahBuilder, IdenticalTrianglesStillSplitDownToOnePerLeaf) {
    scene::Scene scene = scene::load_scene("single_triangle");
    for (int copy = 0; copy < 99; ++copy) {
        scene.triangles.push_back(scene.triangles[0]);
        scene.triangle_materials.push_back(0);
    }
    const BvhBuild build = build_bvh(scene, with_threads(2));
    EXPECT_NO_THROW(check_node_image(build.image, &scene));
}

TEST(BinnedSahBuilder, EveryBinCountGivesAValidBvh) {
    const scene::Scene scene = scene::load_scene("leaves");
    for (int bins : {2, 8, 32, 64}) {
        BuildConfig config;
        config.bins = bins;
        EXPECT_NO_THROW(check_node_image(build_bvh(scene, config).image, &scene)) << bins;
    }
}

TEST(BinnedSahBuilder, NoTrianglesIsAnError) {
    EXPECT_THROW(build_binned_sah({}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace bvhsim::bvh
