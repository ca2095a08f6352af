// The builder's per-node split and partition (bvh/src/sah_binning.h: nodes of two, small nodes,
// binned nodes) on one x86-64 clone against the portable build of the same code, field for
// field and bit for bit: axis, bin, left count, both children's boxes and centroid bounds, and
// the triangles' new order, on random nodes whose coordinates mix lattice values (equal centroids
// and boxes that tie), signed zeros, denormals and large values (centroids stay finite, as a
// scene's do), over every bin count. Included by one file per clone (sah_binning_avx2_test.cpp,
// sah_binning_avx512_test.cpp), each naming its suite SAH_BINNING_SUITE, its target
// SAH_BINNING_TARGET and the CPU check SAH_BINNING_HOST_HAS, as the box32 lane tests do
// (tests/isa_model/box_lanes_cases.h).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <utility>
#include <vector>

#include "sah_binning.h"

namespace bvhsim::bvh::test {
namespace {

using sah::Box4;
using sah::Float4;
using sah::PrimRef;
using sah::Split;

// What the builder does with one node (binned_sah_builder.cpp split_node): its split and
// partition, as the refs' new order, the split and the children's centroid bounds.
struct NodeSplit {
    std::vector<PrimRef> refs;
    Split split;
    std::uint32_t left_count = 0;
    Box4 left_centroids, right_centroids;
};

inline __attribute__((always_inline)) NodeSplit split_node(std::vector<PrimRef> refs,
                                                           const Box4& centroids, int bins) {
    NodeSplit out;
    const auto count = static_cast<std::uint32_t>(refs.size());
    if (count == 2) {
        sah::order_two(refs.data(), centroids, bins);
    } else if (count > sah::kBinlessNode ||
               !sah::split_without_clearing(refs.data(), count, centroids, bins, out.left_centroids,
                                            out.right_centroids, &out.split, &out.left_count)) {
        out.split = sah::find_binned_split(refs.data(), count, centroids,
                                           sah::bin_scale(centroids, bins), bins);
        if (out.split.axis >= 0)
            out.left_count = sah::partition_binned(refs.data(), count, out.split, bins,
                                                   out.left_centroids, out.right_centroids);
    }
    out.refs = std::move(refs);
    return out;
}

// The portable build: this function has the file's own target (SSE2 on x86-64).
NodeSplit portable_split(const std::vector<PrimRef>& refs, const Box4& centroids, int bins) {
    return split_node(refs, centroids, bins);
}

SAH_BINNING_TARGET NodeSplit clone_split(const std::vector<PrimRef>& refs, const Box4& centroids,
                                         int bins) {
    return split_node(refs, centroids, bins);
}

// Near zero: +0 and -0 meet at the boxes' bounds, where min and max keep one of two equal
// values by their operand order.
float zero_heavy_coordinate(std::mt19937& random) {
    static constexpr float kValues[] = {0.0f, -0.0f, 0.0f, -0.0f, 0.5f, 1.0f, 2.0f};
    return kValues[std::uniform_int_distribution<int>(0, 6)(random)];
}

float coordinate(std::mt19937& random) {
    static constexpr float kSpecial[] = {0.0f, -0.0f, 1e-40f, -1e-40f, 1.0e37f, -1.0e37f,
                                         1.0f, -1.0f, 0.5f,   1024.0f, -1024.0f};
    switch (std::uniform_int_distribution<int>(0, 3)(random)) {
        case 0:
            return kSpecial[std::uniform_int_distribution<int>(0, 10)(random)];
        case 1:  // a lattice: equal coordinates, equal centroids
            return static_cast<float>(std::uniform_int_distribution<int>(-3, 3)(random));
        default:
            return std::uniform_real_distribution<float>(-8.0f, 8.0f)(random);
    }
}

std::vector<PrimRef> random_refs(std::mt19937& random, int count, bool zero_heavy) {
    std::vector<PrimRef> refs(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
        float lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
            const float x = zero_heavy ? zero_heavy_coordinate(random) : coordinate(random);
            const float y = zero_heavy ? zero_heavy_coordinate(random) : coordinate(random);
            lo[a] = x < y ? x : y;
            hi[a] = x < y ? y : x;
        }
        float id;
        const auto bits = static_cast<std::uint32_t>(i);
        std::memcpy(&id, &bits, 4);
        refs[static_cast<std::size_t>(i)] = {Float4{lo[0], lo[1], lo[2], id},
                                             Float4{hi[0], hi[1], hi[2], 0.0f}};
    }
    return refs;
}

bool same_bits(const Box4& a, const Box4& b) {  // lanes 0..2: the box (lane 3 is padding)
    return std::memcmp(&a.lo, &b.lo, 12) == 0 && std::memcmp(&a.hi, &b.hi, 12) == 0;
}

bool same_order(const std::vector<PrimRef>& a, const std::vector<PrimRef>& b) {
    return std::memcmp(a.data(), b.data(), a.size() * sizeof(PrimRef)) == 0;
}

TEST(SAH_BINNING_SUITE, SameSplitBoxesAndOrderAsThePortableBuildOnRandomNodes) {
    if (!(SAH_BINNING_HOST_HAS)) GTEST_SKIP() << "the CPU lacks this clone's extensions";
    std::mt19937 random(20261224);
    int split_nodes = 0, reordered = 0, negative_zero_bounds = 0, positive_zero_bounds = 0;
    for (int n = 0; n < 20000; ++n) {
        // Nodes of two, small nodes (sorted or in their used bins) and binned ones.
        const int count = n % 3 == 0   ? std::uniform_int_distribution<int>(2, 16)(random)
                          : n % 3 == 1 ? std::uniform_int_distribution<int>(17, 64)(random)
                                       : std::uniform_int_distribution<int>(65, 400)(random);
        const int bins = std::uniform_int_distribution<int>(2, sah::kMaxBins)(random);
        const std::vector<PrimRef> refs = random_refs(random, count, n % 4 == 0);
        Box4 centroids;
        for (const PrimRef& ref : refs) centroids.extend(ref.centroid2(), ref.centroid2());
        const NodeSplit portable = portable_split(refs, centroids, bins);
        const NodeSplit clone = clone_split(refs, centroids, bins);
        const Split& expected = portable.split;
        ASSERT_EQ(expected.axis, clone.split.axis) << "node " << n;
        ASSERT_EQ(expected.bin, clone.split.bin) << "node " << n;
        ASSERT_EQ(expected.left_count, clone.split.left_count) << "node " << n;
        ASSERT_TRUE(same_bits(expected.left, clone.split.left)) << "node " << n;
        ASSERT_TRUE(same_bits(expected.right, clone.split.right)) << "node " << n;
        ASSERT_EQ(portable.left_count, clone.left_count) << "node " << n;
        ASSERT_TRUE(same_bits(portable.left_centroids, clone.left_centroids)) << "node " << n;
        ASSERT_TRUE(same_bits(portable.right_centroids, clone.right_centroids)) << "node " << n;
        ASSERT_TRUE(same_order(portable.refs, clone.refs)) << "node " << n;
        if (expected.axis >= 0) {
            EXPECT_EQ(portable.left_count, expected.left_count) << "node " << n;
        }
        reordered += !same_order(portable.refs, refs);
        split_nodes += expected.axis >= 0;
        for (const Box4* box : {&expected.left, &expected.right})
            for (int a = 0; a < 3; ++a)
                for (float bound : {(*box).lo[a], (*box).hi[a]}) {
                    negative_zero_bounds += bound == 0.0f && std::signbit(bound);
                    positive_zero_bounds += bound == 0.0f && !std::signbit(bound);
                }
    }
    // The nodes reach splits, and bounds of either zero (where min/max operand order shows).
    EXPECT_GT(split_nodes, 12000);
    EXPECT_GT(reordered, 10000);
    EXPECT_GT(negative_zero_bounds, 1000);
    EXPECT_GT(positive_zero_bounds, 1000);
}

}  // namespace
}  // namespace bvhsim::bvh::test
