// Box node rules of docs/instruction.md §6 (slab test) and §6.3
// (sort), one test per rule, plus the hard numerical cases.
#include <gtest/gtest.h>

#include "isa_test_util.h"

namespace bvhsim::isa::test {
namespace {

constexpr uint32_t kInvalid = BVH_INVALID_NODE;

// Children 13 (box at x in [3,4]) and 21 (x in [1,2]); the ray runs along +x through both.
std::vector<uint32_t> two_boxes_on_x() {
    return box32_node({{{3, 0, 0}, {4, 1, 1}}, {{1, 0, 0}, {2, 1, 1}}});
}

TEST(BoxTest, SlabTestHitsAndSortsNearestFirst_6_2_and_6_3) {
    const auto r = run(two_boxes_on_x(), 5, make_ray({0, 0.5f, 0.5f}, {1, 0, 0}));
    EXPECT_EQ(r.result, (Words4{21, 13, kInvalid, kInvalid}));
    EXPECT_EQ(r.approx, (Words4{0, 0, 0, 0})) << "the baseline returns no approx words";
}

TEST(BoxTest, MissIsInvalidPointer_6_1) {
    const auto r = run(two_boxes_on_x(), 5, make_ray({0, 5, 0.5f}, {1, 0, 0}));
    EXPECT_EQ(r.result, (Words4{kInvalid, kInvalid, kInvalid, kInvalid}));
}

TEST(BoxTest, EqualityCountsAsHit_6_2) {
    // Touching an edge: t0 = t1 = 1 exactly, a hit even with box_grow = 0.
    auto memory = box32_node({{{1, -2, 0}, {2, 1, 1}}});
    BvhDescriptor desc = descriptor_for(memory);
    desc.box_grow = 0;
    const auto r = run(memory, 5, make_ray({0, 0, 0.5f}, {1, 1, 0}), &desc);
    EXPECT_EQ(r.result[0], 13u);
}

TEST(BoxTest, BoxGrowWidensTheFarDistance_6_2) {
    // t_enter = 1 + 2^-23 (x), t_exit = 1 (y): a miss at grow 0, a hit at gpurt's grow 6
    // (factor 1 + 6 * 2^-24 = 1 + 3 * 2^-23).
    auto memory = box32_node({{{std::nextafter(1.0f, 2.0f), -1, 0}, {2, 1, 1}}});
    BvhDescriptor desc = descriptor_for(memory);
    desc.box_grow = 0;
    EXPECT_EQ(run(memory, 5, make_ray({0, 0, 0.5f}, {1, 1, 0}), &desc).result[0], kInvalid);
    desc.box_grow = 1;  // 1 + 2^-24 rounds to 1 (ties to even): still a miss
    EXPECT_EQ(run(memory, 5, make_ray({0, 0, 0.5f}, {1, 1, 0}), &desc).result[0], kInvalid);
    desc.box_grow = 6;
    EXPECT_EQ(run(memory, 5, make_ray({0, 0, 0.5f}, {1, 1, 0}), &desc).result[0], 13u);
}

TEST(BoxTest, InvDirIsUsedAsGiven_6_2) {
    // The hardware never computes inv_dir: a doubled inv_dir doubles every distance. With
    // LOD on, dist29 shows t0 = 2 instead of 1.
    BvhRay ray = make_ray({0, 0.5f, 0.5f}, {1, 0, 0});
    ray.inv_dir[0] = 2.0f;
    const auto r = run_lod(box32_node({{{1, 0, 0}, {2, 1, 1}}}), 5, ray, 0, 0);
    EXPECT_EQ(bvh_approx_distance(r.approx[0]), 2.0f);
}

TEST(BoxTest, OriginOnSlabPlaneWithZeroDirectionIgnoresTheNaNAxis_6_2) {
    // dir.y = 0, inv.y = inf, origin.y = 0 = min.y: (0 - 0) * inf = NaN, dropped by max/min.
    auto memory = box32_node({{{0, 0, 2}, {1, 1, 3}}});
    EXPECT_EQ(run(memory, 5, make_ray({0.5f, 0, 0}, {0, 0, 1})).result[0], 13u);
    // ... and on the max plane: (1 - 1) * inf = NaN in the far distance.
    EXPECT_EQ(run(memory, 5, make_ray({0.5f, 1, 0}, {0, 0, 1})).result[0], 13u);
    // Outside the slab with a zero direction: both planes at -inf (or +inf): a miss.
    EXPECT_EQ(run(memory, 5, make_ray({0.5f, 1.5f, 0}, {0, 0, 1})).result[0], kInvalid);
    EXPECT_EQ(run(memory, 5, make_ray({0.5f, -0.5f, 0}, {0, 0, 1})).result[0], kInvalid);
}

TEST(BoxTest, NegativeZeroDirectionSelectsPlanesByInvDirSign_6_2) {
    // dir.x = -0 gives inv.x = -inf; "inv >= 0" is false, so near and far swap, and the
    // result equals the +0 case.
    auto memory = box32_node({{{0, 0, 2}, {1, 1, 3}}});
    const auto positive = run_lod(memory, 5, make_ray({0.5f, 0.5f, 0}, {0.0f, 0, 1}), 0, 0);
    const auto negative = run_lod(memory, 5, make_ray({0.5f, 0.5f, 0}, {-0.0f, -0.0f, 1}), 0, 0);
    EXPECT_EQ(positive, negative);
    EXPECT_EQ(positive.result[0], 13u);
    // inv_dir = +-0 passed directly collapses that slab to t = +-0: a box ahead is missed,
    // a box around the origin (t0 = 0 <= t1 = -0) is hit.
    BvhRay ray = make_ray({0.5f, 0.5f, 0}, {0, 0, 1});
    ray.inv_dir[0] = -0.0f;
    EXPECT_EQ(run(memory, 5, ray).result[0], BVH_INVALID_NODE);
    const auto around = box32_node({{{0, 0, -1}, {1, 1, 1}}});
    EXPECT_EQ(run(around, 5, ray).result[0], 13u);
}

TEST(BoxTest, AllAxesNaNIsAForcedMiss_6_2) {
    // A zero direction from a point on every slab plane: all three axes 0 * inf = NaN.
    auto point = box32_node({{{0, 0, 0}, {0, 0, 0}}});
    EXPECT_EQ(run(point, 5, make_ray({0, 0, 0}, {0, 0, 0})).result[0], kInvalid);
    // A box stored as NaN is always a miss (RADV relies on it for empty slots).
    auto nan_box = box32_node({{{kNaN, kNaN, kNaN}, {kNaN, kNaN, kNaN}}});
    EXPECT_EQ(run(nan_box, 5, make_ray({0, 0, 0}, {1, 1, 1})).result[0], kInvalid);
}

TEST(BoxTest, NaNInOriginOrDirectionOperands) {
    auto memory = box32_node({{{1, 0, 0}, {2, 1, 1}}});
    // NaN in one origin component poisons that axis only: the others decide (a hit here).
    EXPECT_EQ(run(memory, 5, make_ray({0, kNaN, 0.5f}, {1, 0, 0})).result[0], 13u);
    // NaN in every component: a forced miss.
    EXPECT_EQ(run(memory, 5, make_ray({kNaN, kNaN, kNaN}, {1, 0, 0})).result[0], kInvalid);
    BvhRay ray = make_ray({0, 0.5f, 0.5f}, {1, 0, 0});
    ray.inv_dir[0] = ray.inv_dir[1] = ray.inv_dir[2] = kNaN;
    EXPECT_EQ(run(memory, 5, ray).result[0], kInvalid);
}

TEST(BoxTest, RayExtentZeroNegativeInfiniteAndNaN_6_2) {
    auto around_origin = box32_node({{{-1, -1, -1}, {1, 1, 1}}, {{2, -1, -1}, {3, 1, 1}}});
    const auto ray = [](float extent) { return make_ray({0, 0, 0}, {1, 0, 0}, extent); };
    // extent 0: only the box around the origin (t0 = t1 = 0).
    EXPECT_EQ(run(around_origin, 5, ray(0.0f)).result, (Words4{13, kInvalid, kInvalid, kInvalid}));
    // Negative extent: t1 < 0 <= t0, nothing is hit, not even the box around the origin.
    EXPECT_EQ(run(around_origin, 5, ray(-1.0f)).result[0], kInvalid);
    // Infinite extent: both, sorted (keys 0 and 2).
    EXPECT_EQ(run(around_origin, 5, ray(kInf)).result, (Words4{13, 21, kInvalid, kInvalid}));
    // NaN extent is dropped by the NaN-ignoring min: it behaves as an infinite extent
    // (NaN operands: docs/instruction.md §13, docs/decisions.md §1; isa_model/README.md).
    EXPECT_EQ(run(around_origin, 5, ray(kNaN)).result, (Words4{13, 21, kInvalid, kInvalid}));
    // Extent 2.5 reaches the second box's entry at 2.
    EXPECT_EQ(run(around_origin, 5, ray(2.5f)).result, (Words4{13, 21, kInvalid, kInvalid}));
    EXPECT_EQ(run(around_origin, 5, ray(1.5f)).result, (Words4{13, kInvalid, kInvalid, kInvalid}));
}

TEST(BoxTest, FlatAndPointBoxes) {
    // A flat box (zero thickness in z) crossed by the ray: t0 = t1 = 2.
    auto flat = box32_node({{{0, 0, 2}, {1, 1, 2}}});
    EXPECT_EQ(run(flat, 5, make_ray({0.5f, 0.5f, 0}, {0, 0, 1})).result[0], 13u);
    // A point box on the ray's line, and one beside it.
    auto point = box32_node({{{3, 0, 0}, {3, 0, 0}}, {{3, 0.5f, 0}, {3, 0.5f, 0}}});
    EXPECT_EQ(run(point, 5, make_ray({0, 0, 0}, {1, 0, 0})).result,
              (Words4{13, kInvalid, kInvalid, kInvalid}));
}

TEST(BoxTest, HugeCoordinates) {
    auto huge = box32_node({{{-3e38f, -3e38f, -3e38f}, {3e38f, 3e38f, 3e38f}}});
    EXPECT_EQ(run(huge, 5, make_ray({0, 0, 0}, {1, 1, 1})).result[0], 13u);
    // max - origin overflows to +inf: t_enter = t_exit = +inf. The test still reports a hit
    // when the extent is infinite (inf <= inf), and none for a finite extent.
    auto far_box = box32_node({{{1e38f, -1, -1}, {3e38f, 1, 1}}});
    BvhRay ray = make_ray({-3e38f, 0, 0}, {1, 0, 0});
    EXPECT_EQ(run(far_box, 5, ray).result[0], 13u);
    ray.extent = 3e38f;
    EXPECT_EQ(run(far_box, 5, ray).result[0], kInvalid);
}

TEST(BoxTest, TinyAndDenormalCoordinatesSortExactly) {
    // Boxes at 2^-126 = 1.2e-38 (the smallest normal) and at the smallest denormals: distances are
    // exact and the sort orders them correctly.
    const float d1 = f32(1), d2 = f32(2), d3 = f32(3);
    auto memory = box32_node({{{0x1p-126f, -1, -1}, {0x1p-125f, 1, 1}},
                              {{d3, -1, -1}, {1e-30f, 1, 1}},
                              {{d1, -1, -1}, {d2, 1, 1}}});
    const auto r = run_lod(memory, 5, make_ray({0, 0, 0}, {1, 0, 0}), 0, 0);
    EXPECT_EQ(r.result, (Words4{29, 21, 13, kInvalid}));
    EXPECT_EQ(bvh_approx_distance(r.approx[2]), 0x1p-126f) << "dist29 of FLT_MIN is exact";
    // Denormal distances: dist29 drops the two low bits (conservative).
    EXPECT_EQ(bits(bvh_approx_distance(r.approx[0])), 0u);
    EXPECT_EQ(bits(bvh_approx_distance(r.approx[1])), 0u);
}

TEST(BoxTest, SortNetworkTiesKeepOrderWhenAllEqual_6_3) {
    // Four boxes around the origin: every key is t0 = 0; strict < never swaps.
    Box around{{-1, -1, -1}, {1, 1, 1}};
    const auto r =
        run(box32_node({around, around, around, around}), 5, make_ray({0, 0, 0}, {1, 0, 0}));
    EXPECT_EQ(r.result, (Words4{13, 21, 29, 37}));
}

TEST(BoxTest, SortNetworkIsNotStable_6_3) {
    // Keys (2, 1, 1, 0) for children (13, 21, 29, 37). CE(0,2) CE(1,3) CE(0,1) CE(2,3) CE(1,2)
    // gives 37, 29, 21, 13: the equal keys of 21 and 29 come out swapped.
    auto memory = box32_node({{{2, -1, -1}, {9, 1, 1}},
                              {{1, -1, -1}, {9, 1, 1}},
                              {{1, -1, -1}, {9, 1, 1}},
                              {{0.5f, -1, -1}, {9, 1, 1}}});
    const auto r = run(memory, 5, make_ray({0.5f, 0, 0}, {1, 0, 0}));
    EXPECT_EQ(r.result, (Words4{37, 29, 21, 13}));
}

TEST(BoxTest, SortCompactsHitsToTheFront_6_3) {
    auto memory = box32_node({{{0, 5, 0}, {1, 6, 1}},      // miss
                              {{3, -1, -1}, {4, 1, 1}},    // hit at 3
                              {{0, 7, 0}, {1, 8, 1}},      // miss
                              {{1, -1, -1}, {2, 1, 1}}});  // hit at 1
    EXPECT_EQ(run(memory, 5, make_ray({0, 0, 0}, {1, 0, 0})).result,
              (Words4{37, 21, kInvalid, kInvalid}));
}

TEST(BoxTest, SortDisabledLeavesNodeOrderWithHoles_6_3) {
    auto memory = box32_node({{{0, 5, 0}, {1, 6, 1}},
                              {{3, -1, -1}, {4, 1, 1}},
                              {{0, 7, 0}, {1, 8, 1}},
                              {{1, -1, -1}, {2, 1, 1}}});
    BvhDescriptor desc = descriptor_for(memory);
    desc.box_sort = 0;
    EXPECT_EQ(run(memory, 5, make_ray({0, 0, 0}, {1, 0, 0}), &desc).result,
              (Words4{kInvalid, 21, kInvalid, 37}));
}

TEST(BoxTest, AllInvalidChildren_5_1) {
    auto memory = box32_node({});
    EXPECT_EQ(run(memory, 5, make_ray({0, 0, 0}, {1, 1, 1})).result,
              (Words4{kInvalid, kInvalid, kInvalid, kInvalid}));
    // A zero box (gpurt leaves empty slots zero-initialised) around the origin is "hit", but
    // the stored INVALID pointer is what a hit returns.
    auto zero_boxes =
        box32_node({{{0, 0, 0}, {0, 0, 0}}}, {kInvalid, kInvalid, kInvalid, kInvalid});
    EXPECT_EQ(run(zero_boxes, 5, make_ray({0, 0, 0}, {1, 1, 1})).result[0], kInvalid);
}

TEST(BoxTest, Box16WidensHalvesExactly_5_2) {
    BvhBox16Node node{};
    for (auto& child : node.child) child = kInvalid;
    node.child[0] = 13;
    // min = (1, 0, 0), max = (2, 1, 1) as halves: 1 = 0x3c00, 2 = 0x4000, 0 = 0x0000.
    node.bounds[0][0] = 0x3c00u | (0x0000u << 16);  // min.x | min.y
    node.bounds[0][1] = 0x0000u | (0x4000u << 16);  // min.z | max.x
    node.bounds[0][2] = 0x3c00u | (0x3c00u << 16);  // max.y | max.z
    std::vector<uint32_t> memory(BVH_BOX16_WORDS);
    std::memcpy(memory.data(), &node, sizeof node);
    const auto r = run_lod(memory, 4, make_ray({0, 0.5f, 0.5f}, {1, 0, 0}), 10.0f, 10.0f);
    EXPECT_EQ(r.result[0], 13u);
    EXPECT_EQ(bvh_approx_distance(r.approx[0]), 1.0f);
    EXPECT_EQ(bvh_approx_accepted(r.approx[0]), 0u) << "box16 has no emissive mask: never a proxy";
}

TEST(BoxTest, OutOfBoundsNodeReturnsAllOnes_3_and_13_q7) {
    auto memory = two_boxes_on_x();
    BvhDescriptor desc = descriptor_for(memory);
    desc.size = 0;  // one 64-byte node: a box32 needs two
    const auto r = run(memory, 5, make_ray({0, 0.5f, 0.5f}, {1, 0, 0}), &desc);
    EXPECT_EQ(r.result, (Words4{kInvalid, kInvalid, kInvalid, kInvalid}));
    // A pointer past the memory image, whatever the descriptor says.
    desc.size = 1000;
    EXPECT_EQ(run(memory, 13, make_ray({0, 0.5f, 0.5f}, {1, 0, 0}), &desc).result[0], kInvalid);
}

TEST(BoxTest, UserNodesReturnAllOnes_4_4) {
    auto memory = two_boxes_on_x();
    for (uint32_t type : {6u, 7u}) {
        const auto r = run_lod(memory, type, make_ray({0, 0.5f, 0.5f}, {1, 0, 0}), 1, 1);
        EXPECT_EQ(r.result, (Words4{kInvalid, kInvalid, kInvalid, kInvalid}));
        EXPECT_EQ(r.approx, (Words4{0, 0, 0, 0}));
    }
}

}  // namespace
}  // namespace bvhsim::isa::test
