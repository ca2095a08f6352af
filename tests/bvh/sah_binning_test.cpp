// The small-node split's two forms (bvh/src/sah_binning.h): without zeros or NaNs among the
// bounds, the split found in bins (find_small_split_in_bins) is the sorted one's
// (find_small_split) field for field and bit for bit; and bounds_need_order finds the
// bounds that need the sorted form.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "sah_binning.h"

namespace bvhsim::bvh::test {
namespace {

using sah::Box4;
using sah::Float4;
using sah::Int4;
using sah::PrimRef;
using sah::Split;

// Zero-free coordinates: a lattice (ties between boxes and centroids), tiny and large values.
float nonzero_coordinate(std::mt19937& random) {
    static constexpr float kSpecial[] = {1e-40f, -1e-40f, 1.0e37f, -1.0e37f, 0.5f, -0.5f};
    switch (std::uniform_int_distribution<int>(0, 3)(random)) {
        case 0:
            return kSpecial[std::uniform_int_distribution<int>(0, 5)(random)];
        case 1: {
            const int k = std::uniform_int_distribution<int>(1, 3)(random);
            return std::uniform_int_distribution<int>(0, 1)(random) ? k : -k;
        }
        default: {
            const float x = std::uniform_real_distribution<float>(-8.0f, 8.0f)(random);
            return x == 0.0f ? 1.0f : x;
        }
    }
}

std::vector<PrimRef> nonzero_refs(std::mt19937& random, int count) {
    std::vector<PrimRef> refs(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
        float lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
            const float x = nonzero_coordinate(random), y = nonzero_coordinate(random);
            lo[a] = x < y ? x : y;
            hi[a] = x < y ? y : x;
        }
        refs[static_cast<std::size_t>(i)] = {Float4{lo[0], lo[1], lo[2], 0.0f},
                                             Float4{hi[0], hi[1], hi[2], 0.0f}};
    }
    return refs;
}

bool same_bits(const Box4& a, const Box4& b) {
    return std::memcmp(&a.lo, &b.lo, 12) == 0 && std::memcmp(&a.hi, &b.hi, 12) == 0;
}

// The split in the used bins against the sorted one (up to kSmallNode triangles) or the binned
// one (up to kBinlessNode), on nodes whose bounds need no order.
TEST(SahSmallSplit, InBinsEqualsSortedAndBinnedWithoutZeroOrNanBounds) {
    std::mt19937 random(1224);
    int splits = 0;
    for (int n = 0; n < 50000; ++n) {
        const bool small = n % 2 == 0;
        const auto count = static_cast<std::uint32_t>(std::uniform_int_distribution<int>(
            small ? 3 : static_cast<int>(sah::kSmallNode) + 1,
            static_cast<int>(small ? sah::kSmallNode : sah::kBinlessNode))(random));
        const int bin_count = std::uniform_int_distribution<int>(2, sah::kMaxBins)(random);
        const std::vector<PrimRef> refs = nonzero_refs(random, static_cast<int>(count));
        ASSERT_FALSE(sah::bounds_need_order(refs.data(), count));
        Box4 centroids;
        for (const PrimRef& ref : refs) centroids.extend(ref.centroid2(), ref.centroid2());
        const Float4 scale = sah::bin_scale(centroids, bin_count);
        const Int4 last_bin = Int4{bin_count - 1, bin_count - 1, bin_count - 1, 0};
        Int4 bins[sah::kBinlessNode];
        for (std::uint32_t i = 0; i < count; ++i)
            bins[i] = sah::bin_of(refs[i].centroid2(), centroids.lo, scale, last_bin);
        const Split expected =
            small ? sah::find_small_split(refs.data(), count, centroids, scale, bins)
                  : sah::find_binned_split(refs.data(), count, centroids, scale, bin_count);
        const Split binned =
            sah::find_small_split_in_bins(refs.data(), count, centroids, scale, bins);
        ASSERT_EQ(expected.axis, binned.axis) << "node " << n;
        ASSERT_EQ(expected.bin, binned.bin) << "node " << n;
        ASSERT_EQ(expected.left_count, binned.left_count) << "node " << n;
        ASSERT_TRUE(same_bits(expected.left, binned.left)) << "node " << n;
        ASSERT_TRUE(same_bits(expected.right, binned.right)) << "node " << n;
        splits += expected.axis >= 0;
    }
    EXPECT_GT(splits, 45000);
}

TEST(SahSmallSplit, ZerosNansAndInvertedBoxesNeedOrder) {
    for (const float bound : {0.0f, -0.0f, std::numeric_limits<float>::quiet_NaN()}) {
        for (int lane = 0; lane < 6; ++lane) {
            std::vector<PrimRef> refs = {{Float4{1, 1, 1, 0}, Float4{2, 2, 2, 0}},
                                         {Float4{3, 3, 3, 0}, Float4{4, 4, 4, 0}},
                                         {Float4{5, 5, 5, 0}, Float4{6, 6, 6, 0}}};
            ASSERT_FALSE(sah::bounds_need_order(refs.data(), 3));
            (lane < 3 ? refs[2].lo : refs[2].hi)[lane % 3] = bound;
            EXPECT_TRUE(sah::bounds_need_order(refs.data(), 3)) << bound << " " << lane;
        }
    }
    // An inverted box (lo > hi), which half_area() reads as empty, needs it too.
    for (int axis = 0; axis < 3; ++axis) {
        std::vector<PrimRef> refs = {{Float4{1, 1, 1, 0}, Float4{2, 2, 2, 0}}};
        refs[0].lo[axis] = 3.0f;
        EXPECT_TRUE(sah::bounds_need_order(refs.data(), 1)) << axis;
    }
    // Lane 3 is the triangle's index, not a bound: index 0 reads as +0 and does not count.
    const std::vector<PrimRef> indexed = {{Float4{1, 1, 1, 0.0f}, Float4{2, 2, 2, 0.0f}}};
    EXPECT_FALSE(sah::bounds_need_order(indexed.data(), 1));
}

}  // namespace
}  // namespace bvhsim::bvh::test
