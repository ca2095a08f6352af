// The LOD extension of docs/instruction.md §14: the accept rule, its boundary, the entry axis and
// the approx word (after Ikeda, Kulkarni, Harada 2022, §2.2 and Listing 1).
#include <gtest/gtest.h>

#include <random>

#include "isa_test_util.h"

namespace bvhsim::isa::test {
namespace {

// One unit box at x in [4, 5], centred on the ray: |d| = sqrt(3), |c| = 4.5.
std::vector<uint32_t> unit_box_ahead(uint32_t emissive_mask = 0) {
    return box32_node({{{4, -0.5f, -0.5f}, {5, 0.5f, 0.5f}}}, {13, 21, 29, 37}, emissive_mask);
}
const BvhRay kAlongX = make_ray({0, 0, 0}, {1, 0, 0});

TEST(Lod, ZeroConeNeverAcceptsAndKeepsBaselineWords) {
    std::mt19937 random(42);
    std::uniform_real_distribution<float> coordinate(-10, 10), size(0, 3);
    for (int i = 0; i < 5000; ++i) {
        std::vector<Box> boxes;
        for (int k = 0; k < 4; ++k) {
            Box box;
            for (int a = 0; a < 3; ++a) {
                box.min[a] = coordinate(random);
                box.max[a] = box.min[a] + (i % 7 == 0 ? 0.0f : size(random));  // point boxes too
            }
            boxes.push_back(box);
        }
        const auto memory = box32_node(boxes);
        const BvhRay ray = make_ray({coordinate(random), coordinate(random), coordinate(random)},
                                    {coordinate(random), coordinate(random), coordinate(random)});
        const auto lod = run_lod(memory, 5, ray, 0.0f, 0.0f);
        EXPECT_EQ(lod.result, run(memory, 5, ray).result);
        for (uint32_t word : lod.approx) ASSERT_EQ(bvh_approx_accepted(word), 0u);
    }
}

TEST(Lod, PointBoxIsNotAcceptedByAZeroCone) {
    const auto memory = box32_node({{{3, 0, 0}, {3, 0, 0}}});
    const auto r = run_lod(memory, 5, kAlongX, 0.0f, 0.0f);
    ASSERT_EQ(r.result[0], 13u);
    EXPECT_EQ(bvh_approx_accepted(r.approx[0]), 0u) << "|d| = 0 < 0 is false: strict <";
    EXPECT_EQ(bvh_approx_accepted(run_lod(memory, 5, kAlongX, 0.0f, 1e-30f).approx[0]), 1u);
}

// The same fp32 operations as bvh_lod_size_test, to find the exact boundary.
float diagonal_of(const Box& b) {
    const float d[3] = {b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]};
    return std::sqrt((d[0] * d[0] + d[1] * d[1]) + d[2] * d[2]);
}
float centre_distance_of(const Box& b, const BvhRay& ray) {
    float c[3];
    for (int a = 0; a < 3; ++a) c[a] = (b.min[a] + b.max[a]) * 0.5f - ray.origin[a];
    return std::sqrt((c[0] * c[0] + c[1] * c[1]) + c[2] * c[2]);
}

TEST(Lod, AcceptsExactlyWhenTheInequalityHolds_TanBoundary) {
    std::mt19937 random(3);
    std::uniform_real_distribution<float> coordinate(1, 20), size(0.01f, 4);
    for (int i = 0; i < 500; ++i) {
        Box box;
        for (int a = 0; a < 3; ++a) {
            box.min[a] = coordinate(random);
            box.max[a] = box.min[a] + size(random);
        }
        const BvhRay ray =
            make_ray({0, 0, 0}, {(box.min[0] + box.max[0]) / 2, (box.min[1] + box.max[1]) / 2,
                                 (box.min[2] + box.max[2]) / 2});
        const float diagonal = diagonal_of(box), twice_c = 2.0f * centre_distance_of(box, ray);
        // The smallest tan with (2|c|) tan + 0 > |d|.
        float tan = diagonal / twice_c;
        while (twice_c * tan + 2.0f * 0.0f > diagonal) tan = std::nextafter(tan, 0.0f);
        while (!(twice_c * tan + 2.0f * 0.0f > diagonal)) tan = std::nextafter(tan, kInf);
        const auto memory = box32_node({box});
        const auto above = run_lod(memory, 5, ray, tan, 0.0f);
        const auto below = run_lod(memory, 5, ray, std::nextafter(tan, 0.0f), 0.0f);
        ASSERT_EQ(above.result[0], 13u);
        EXPECT_EQ(bvh_approx_accepted(above.approx[0]), 1u) << "tan " << tan;
        EXPECT_EQ(bvh_approx_accepted(below.approx[0]), 0u) << "tan " << std::nextafter(tan, 0.0f);
    }
}

TEST(Lod, AcceptsExactlyWhenTheInequalityHolds_WidthBoundary) {
    // lod_tan = 0: accept iff 2 w > |d|. At w = |d| / 2 (exact: halving is exact) equality
    // rejects; the next float up accepts.
    const float diagonal = diagonal_of({{4, -0.5f, -0.5f}, {5, 0.5f, 0.5f}});
    const float half = diagonal * 0.5f;
    EXPECT_EQ(bvh_approx_accepted(run_lod(unit_box_ahead(), 5, kAlongX, 0.0f, half).approx[0]), 0u);
    EXPECT_EQ(
        bvh_approx_accepted(
            run_lod(unit_box_ahead(), 5, kAlongX, 0.0f, std::nextafter(half, kInf)).approx[0]),
        1u);
}

TEST(Lod, NeverAcceptsAnEmissiveChild) {
    EXPECT_EQ(bvh_approx_accepted(run_lod(unit_box_ahead(0), 5, kAlongX, 100.0f, 100.0f).approx[0]),
              1u);
    const auto r = run_lod(unit_box_ahead(1), 5, kAlongX, 100.0f, 100.0f);
    EXPECT_EQ(r.result[0], 13u);
    EXPECT_EQ(bvh_approx_accepted(r.approx[0]), 0u);
    EXPECT_EQ(bvh_approx_distance(r.approx[0]), 4.0f) << "distance and axis are still reported";
    // The mask bit is per child slot: bit 1 does not protect slot 0.
    EXPECT_EQ(bvh_approx_accepted(run_lod(unit_box_ahead(2), 5, kAlongX, 100.0f, 100.0f).approx[0]),
              1u);
}

TEST(Lod, NeverAcceptsABoxThatContainsTheOrigin) {
    const auto around = box32_node({{{-1, -1, -1}, {1, 1, 1}}});
    const auto r = run_lod(around, 5, kAlongX, 100.0f, 100.0f);
    EXPECT_EQ(r.result[0], 13u);
    EXPECT_EQ(bvh_approx_accepted(r.approx[0]), 0u);
    EXPECT_EQ(bvh_approx_axis(r.approx[0]), 3u) << "no entry face from inside";
    // Origin on the box surface (t_enter = 0): also inside for the rule.
    const auto touching = box32_node({{{0, -1, -1}, {1, 1, 1}}});
    EXPECT_EQ(bvh_approx_accepted(run_lod(touching, 5, kAlongX, 100.0f, 100.0f).approx[0]), 0u);
}

TEST(Lod, NeverAcceptsAMissedChildAndMissesCarryNoWord) {
    const auto r = run_lod(unit_box_ahead(), 5, make_ray({0, 0, 0}, {-1, 0, 0}), 100.0f, 100.0f);
    EXPECT_EQ(r.result,
              (Words4{BVH_INVALID_NODE, BVH_INVALID_NODE, BVH_INVALID_NODE, BVH_INVALID_NODE}));
    EXPECT_EQ(r.approx, (Words4{0, 0, 0, 0}));
}

TEST(Lod, OverflowAndNaNReject) {
    // |d| overflows (a box spanning the float range) while the cone is huge: no false accept.
    const auto vast = box32_node({{{-3e38f, -3e38f, 1}, {3e38f, 3e38f, 3e38f}}});
    EXPECT_EQ(bvh_approx_accepted(
                  run_lod(vast, 5, make_ray({0, 0, 0}, {0, 0, 1}), 3e38f, 3e38f).approx[0]),
              0u);
    // An rhs that overflows (2 w = inf, or tan = inf) rejects even a small box.
    EXPECT_EQ(bvh_approx_accepted(run_lod(unit_box_ahead(), 5, kAlongX, 0.0f, 3e38f).approx[0]),
              0u);
    EXPECT_EQ(bvh_approx_accepted(run_lod(unit_box_ahead(), 5, kAlongX, kInf, 0.0f).approx[0]), 0u);
    EXPECT_EQ(bvh_approx_accepted(run_lod(unit_box_ahead(), 5, kAlongX, kNaN, 1.0f).approx[0]), 0u);
    EXPECT_EQ(bvh_approx_accepted(run_lod(unit_box_ahead(), 5, kAlongX, 1.0f, kNaN).approx[0]), 0u);
    // A huge but finite cone on a normal box accepts: rejection is about overflow, not size.
    EXPECT_EQ(bvh_approx_accepted(run_lod(unit_box_ahead(), 5, kAlongX, 1e30f, 1e30f).approx[0]),
              1u);
}

TEST(Lod, EntryAxisNamesTheEntryFace) {
    const auto box = box32_node({{{4, -1, -1}, {5, 1, 1}}});
    EXPECT_EQ(
        bvh_approx_axis(run_lod(box, 5, make_ray({0, 0, 0}, {1, 0.1f, 0.1f}), 0, 0).approx[0]), 0u);
    const auto above = box32_node({{{-1, 4, -1}, {1, 5, 1}}});
    EXPECT_EQ(bvh_approx_axis(run_lod(above, 5, make_ray({0, 0, 0}, {0.1f, 1, 0}), 0, 0).approx[0]),
              1u);
    const auto ahead_z = box32_node({{{-1, -1, 4}, {1, 1, 5}}});
    EXPECT_EQ(
        bvh_approx_axis(run_lod(ahead_z, 5, make_ray({0, 0, 9}, {0, 0.1f, -1}), 0, 0).approx[0]),
        2u)
        << "entering the +z face from above along -z";
}

TEST(Lod, EntryAxisTiesGoToTheLowestAxis) {
    // Through the box's edge where the x and y faces meet: equal near distances, axis x.
    const auto box = box32_node({{{2, 2, -1}, {3, 3, 1}}});
    EXPECT_EQ(bvh_approx_axis(run_lod(box, 5, make_ray({0, 0, 0}, {1, 1, 0}), 0, 0).approx[0]), 0u);
    // y and z tie: axis y. Through a corner (x, y, z all equal): axis x.
    const auto yz = box32_node({{{-1, 2, 2}, {1, 3, 3}}});
    EXPECT_EQ(bvh_approx_axis(run_lod(yz, 5, make_ray({0, 0, 0}, {0, 1, 1}), 0, 0).approx[0]), 1u);
    const auto corner = box32_node({{{2, 2, 2}, {3, 3, 3}}});
    EXPECT_EQ(bvh_approx_axis(run_lod(corner, 5, make_ray({0, 0, 0}, {1, 1, 1}), 0, 0).approx[0]),
              0u);
}

TEST(Lod, ApproxWordTravelsWithItsChildThroughTheSort) {
    // Children at 3 (slot 0, emissive) and 1 (slot 1): sorted 21 then 13, and the emissive
    // child's word (not accepted) follows pointer 13 to slot 1.
    const auto memory =
        box32_node({{{3, 0, 0}, {4, 1, 1}}, {{1, 0, 0}, {2, 1, 1}}}, {13, 21, 29, 37}, 1);
    const auto r = run_lod(memory, 5, make_ray({0, 0.5f, 0.5f}, {1, 0, 0}), 10.0f, 0.0f);
    EXPECT_EQ(r.result, (Words4{21, 13, BVH_INVALID_NODE, BVH_INVALID_NODE}));
    EXPECT_EQ(r.approx[0], (bvh_dist29_encode(1.0f) << 3) | (0u << 1) | 1u);
    EXPECT_EQ(r.approx[1], (bvh_dist29_encode(3.0f) << 3) | (0u << 1) | 0u);
    EXPECT_EQ(r.approx[2], 0u);
}

TEST(Lod, TriangleNodesCarryNoApproxWord) {
    const auto memory = triangle_node({0, 0, 2}, {1, 0, 2}, {0, 1, 2});
    const auto base = run(memory, 0, make_ray({0.25f, 0.25f, 0}, {0, 0, 1}));
    const auto lod = run_lod(memory, 0, make_ray({0.25f, 0.25f, 0}, {0, 0, 1}), 100.0f, 100.0f);
    EXPECT_EQ(lod.result, base.result);
    EXPECT_EQ(lod.approx, (Words4{0, 0, 0, 0}));
}

}  // namespace
}  // namespace bvhsim::isa::test
