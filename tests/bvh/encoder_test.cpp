// Tests of the node memory image (bvh/src/node_image_encoder.cpp, docs/instruction.md §14).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "bvh_layout.h"
#include "bvhsim/bvh/build_bvh.h"
#include "bvhsim/bvh/bvh_statistics.h"
#include "bvhsim/scene/fingerprint.h"
#include "bvhsim/scene/scene_source.h"

namespace bvhsim::bvh {
namespace {

float f32(const BvhImage& image, std::size_t word) {
    return bvh_as_f32(image.words[word]);
}

TEST(NodeImage, SingleTriangleGetsABox32Root) {
    const scene::Scene scene = scene::load_scene("single_triangle");
    const BvhImage image = build_bvh(scene).image;
    ASSERT_EQ(image.bytes(), 128u + 64u);
    EXPECT_EQ(BvhImage::root_pointer(), 5u);
    EXPECT_EQ(image.words[0], (128u >> 3) | BVH_NODE_TRIANGLE_0);  // child 0: the triangle
    for (int i = 1; i < 4; ++i) {
        EXPECT_EQ(image.words[i], BVH_INVALID_NODE);
        for (int k = 0; k < 6; ++k) EXPECT_TRUE(std::isnan(f32(image, 4 + 6 * i + k)));
    }
    EXPECT_EQ(image.words[BVH_BOX32_FIRST_TRIANGLE_WORD], 0u);
    EXPECT_EQ(image.words[BVH_BOX32_TRIANGLE_COUNT_WORD], 1u);
    EXPECT_EQ(image.words[BVH_BOX32_EMISSIVE_MASK_WORD], 0u);
    // Child 0's box is the triangle's exact bounds: (-1, 0, 0) .. (1, 1.5, 0).
    EXPECT_EQ(f32(image, 4), -1.0f);
    EXPECT_EQ(f32(image, 8), 1.5f);
    const std::size_t t = 32;  // the triangle node's first word
    for (int corner = 0; corner < 3; ++corner)
        for (int axis = 0; axis < 3; ++axis)
            EXPECT_EQ(f32(image, t + 3 * corner + axis), scene.vertex(0, corner)[axis]);
    EXPECT_EQ(image.words[t + BVH_TRIANGLE_PRIMITIVE_WORD], 0u);
    EXPECT_EQ(image.words[t + BVH_TRIANGLE_ID_WORD], BVH_TRIANGLE_ID_IDENTITY);
}

TEST(NodeImage, ChildrenAreStoredTogetherAndLaidOutDepthFirst) {
    const BvhImage image = build_bvh(scene::load_scene("cornell")).image;
    // The root's children follow it directly, one after the other.
    std::uint64_t expected = 128;
    for (int i = 0; i < 4 && image.words[i] != BVH_INVALID_NODE; ++i) {
        EXPECT_EQ(bvh_node_byte_offset(image.words[i]), expected);
        expected += bvh_node_type(image.words[i]) == BVH_NODE_BOX32 ? 128 : 64;
    }
    // The first box child's children come next (depth first).
    for (int i = 0; i < 4; ++i) {
        if (bvh_node_type(image.words[i]) != BVH_NODE_BOX32) continue;
        const std::size_t child_word = bvh_node_byte_offset(image.words[i]) / 4;
        EXPECT_EQ(bvh_node_byte_offset(image.words[child_word]), expected);
        break;
    }
}

TEST(NodeImage, SubtreesEncodedInParallelKeepTheOneWalkLayout) {
    // The loft's 4-wide tree is deeper than the depth where subtrees are encoded on their own
    // threads: the image is still the layout of one depth-first walk, every box's children in
    // consecutive slots at the end, child 0's subtree first, with no gap.
    const BvhImage image = build_bvh(scene::load_scene("loft")).image;
    std::uint64_t end = 128;
    std::size_t boxes = 0, max_depth = 0;
    std::vector<std::pair<std::uint64_t, std::size_t>> stack = {{0, 0}};
    while (!stack.empty()) {
        const auto [offset, depth] = stack.back();
        stack.pop_back();
        ++boxes;
        max_depth = std::max(max_depth, depth);
        std::vector<std::uint64_t> children;
        for (int i = 0; i < 4; ++i) {
            const std::uint32_t child = image.words[offset / 4 + BVH_BOX32_CHILD_WORD + i];
            if (child == BVH_INVALID_NODE) continue;
            ASSERT_EQ(bvh_node_byte_offset(child), end) << "box at " << offset;
            end += bvh_node_type(child) == BVH_NODE_BOX32 ? 128 : 64;
            if (bvh_node_type(child) == BVH_NODE_BOX32)
                children.push_back(bvh_node_byte_offset(child));
        }
        for (auto it = children.rbegin(); it != children.rend(); ++it)
            stack.push_back({*it, depth + 1});
    }
    EXPECT_EQ(end, image.bytes());
    EXPECT_GT(max_depth, 6u);
    EXPECT_EQ(boxes * 128 + image.triangle_count() * 64, image.bytes());
}

TEST(NodeImage, PerTriangleArraysAreInBvhOrderAndMasksMarkTheLight) {
    const scene::Scene scene = scene::load_scene("cornell");
    const BvhImage image = build_bvh(scene).image;
    std::size_t emissive = 0;
    for (std::size_t i = 0; i < image.triangle_count(); ++i) {
        EXPECT_EQ(image.materials[i], scene.triangle_materials[image.triangle_order[i]]);
        EXPECT_EQ(image.emissive[i] != 0, scene.triangle_is_emissive(image.triangle_order[i]));
        emissive += image.emissive[i];
    }
    EXPECT_EQ(emissive, 2u);                                          // the light quad
    EXPECT_NE(image.words[BVH_BOX32_EMISSIVE_MASK_WORD] & 0xfu, 0u);  // the root sees it
}

TEST(NodeImage, FingerprintIsStableAndSensitive) {
    const BvhImage image = build_bvh(scene::load_scene("torus")).image;
    const std::uint64_t fingerprint = image_fingerprint(image.words);
    EXPECT_EQ(fingerprint, image_fingerprint(build_bvh(scene::load_scene("torus")).image.words));
    std::vector<std::uint32_t> changed(image.words.begin(), image.words.end());
    changed.back() ^= 1u;
    EXPECT_NE(fingerprint, image_fingerprint(changed));
    EXPECT_EQ(scene::fingerprint_hex(0x0123456789abcdefull), "0123456789abcdef");
}

TEST(BvhStatistics, CountsDepthsAndBytes) {
    const scene::Scene scene = scene::load_scene("deep");
    const BvhImage image = build_bvh(scene).image;
    const BvhStatistics stats = measure_bvh(image.words);
    EXPECT_EQ(stats.triangle_nodes, scene.triangle_count());
    EXPECT_EQ(stats.bytes, stats.box32_nodes * 128 + stats.triangle_nodes * 64);
    EXPECT_EQ(stats.bytes, image.bytes());
    EXPECT_GE(stats.max_depth, 25u);  // the scene exists to make the BVH deep (loft: 19)
    EXPECT_GE(stats.max_depth, stats.mean_leaf_depth);
    const BvhStatistics single =
        measure_bvh(build_bvh(scene::load_scene("single_triangle")).image.words);
    EXPECT_EQ(single.max_depth, 1u);
    EXPECT_DOUBLE_EQ(single.sah_cost, 2.0);  // root box + one triangle, both of the root's area
}

}  // namespace
}  // namespace bvhsim::bvh
