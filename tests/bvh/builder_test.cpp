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

// Inner nodes in preorder (binned_sah_builder.h): a walk from the root by the left counts
// reaches every slot once, each child's box lies inside its parent's, and the ranges tile.
TEST(BinnedSahBuilder, BinaryTreeIsInPreorderAndOrderIsAPermutation) {
    const scene::Scene scene = scene::load_scene("torus");
    const BinaryBvh bvh = build_binned_sah(triangle_boxes(scene), with_threads(2));
    const std::size_t n = scene.triangle_count();
    ASSERT_EQ(bvh.nodes.size(), n - 1);
    const BinaryNodeRef root = bvh.root();
    EXPECT_EQ(root.first, 0u);
    EXPECT_EQ(root.count, n);
    std::vector<std::uint32_t> leaves;  // the leaves' first triangles, in walk order
    std::vector<BinaryNodeRef> stack = {root};
    std::size_t next_slot = 0;  // preorder: the left child is popped first
    while (!stack.empty()) {
        const BinaryNodeRef node = stack.back();
        stack.pop_back();
        if (node.is_leaf()) {
            leaves.push_back(node.first);
            continue;
        }
        ASSERT_LT(node.index, bvh.nodes.size());
        EXPECT_EQ(node.index, next_slot++);
        const BinaryNodeRef left = bvh.left(node), right = bvh.right(node);
        ASSERT_GE(left.count, 1u);
        ASSERT_GE(right.count, 1u);
        EXPECT_EQ(left.count + right.count, node.count);
        EXPECT_EQ(right.first, left.first + left.count);
        for (const BinaryNodeRef& child : {left, right}) {
            if (child.is_leaf()) continue;
            const Aabb& inner = bvh.bounds(child);
            const Aabb& outer = bvh.bounds(node);
            for (int k = 0; k < 3; ++k) {
                EXPECT_GE(inner.lo[k], outer.lo[k]);
                EXPECT_LE(inner.hi[k], outer.hi[k]);
            }
        }
        stack.push_back(right);
        stack.push_back(left);
    }
    EXPECT_EQ(next_slot, bvh.nodes.size());
    std::vector<std::uint32_t> in_order(n);
    std::iota(in_order.begin(), in_order.end(), 0u);
    EXPECT_EQ(leaves, in_order);
    std::vector<std::uint32_t> sorted = bvh.triangle_order;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted, in_order);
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
                            a.left_count == b.left_count)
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
