// Cases where only one side of a rule is wrong: a NaN on one end of the slab interval only,
// and a triangle point outside exactly one barycentric bound. Tests that make both sides NaN,
// or leave a triangle across two bounds at once, cannot tell `||` from `&&` or notice one
// dropped bound (RDNA2 ISA guide: image_bvh_intersect_ray; gpurt fast_intersect_bbox and
// fast_intersect_triangle, docs/instruction.md).
#include <gtest/gtest.h>

#include "isa_test_util.h"

namespace bvhsim::isa::test {
namespace {

constexpr uint32_t kInvalid = BVH_INVALID_NODE;

// The unit cube [0,1]^3 as child 13 of a box32 node at byte 0 (pointer 5).
std::vector<uint32_t> unit_cube() {
    return box32_node({{{0, 0, 0}, {1, 1, 1}}});
}

TEST(OneSidedNaN, ZeroDirectionFromTheMinCornerIsAForcedMiss) {
    // inv_dir = +inf on every axis. Near planes: (0 - 0) * inf = NaN on all three axes, so
    // t_enter is NaN; far planes: (1 - 0) * inf = +inf, so t_exit is +inf. Only t_enter is
    // NaN, and that alone forces the miss.
    const auto r = run(unit_cube(), 5, make_ray({0, 0, 0}, {0, 0, 0}));
    EXPECT_EQ(r.result, (Words4{kInvalid, kInvalid, kInvalid, kInvalid}));
}

TEST(OneSidedNaN, ZeroDirectionFromTheMaxCornerIsAForcedMiss) {
    // Near planes: (0 - 1) * inf = -inf, so t_enter = -inf; far planes: (1 - 1) * inf = NaN
    // on every axis, so only t_exit is NaN.
    const auto r = run(unit_cube(), 5, make_ray({1, 1, 1}, {0, 0, 0}));
    EXPECT_EQ(r.result, (Words4{kInvalid, kInvalid, kInvalid, kInvalid}));
}

TEST(OneSidedNaN, TheSameCornersHitWhenOnlySomeAxesAreNaN) {
    // The control: with a real direction along x, the NaN axes y and z are dropped and the
    // finite x axis decides, so the same corners hit. The two misses above come from the
    // all-NaN rule, not from the corner position.
    EXPECT_EQ(run(unit_cube(), 5, make_ray({0, 0, 0}, {1, 0, 0})).result[0], 13u);
    EXPECT_EQ(run(unit_cube(), 5, make_ray({1, 1, 1}, {-1, 0, 0})).result[0], 13u);
}

// The triangle (0,0,2) (1,0,2) (0,1,2): u is the weight of (1,0,2), so u follows x and v y.
std::vector<uint32_t> unit_triangle() {
    return triangle_node({0, 0, 2}, {1, 0, 2}, {0, 1, 2});
}

// A point with u = 0.25, v = -0.25: u >= 0, u <= 1 and u + v = 0 <= 1 all pass, so only
// the v < 0 bound rejects it. Likewise u = -0.25, v = 0.25 for the u < 0 bound.
TEST(OneBarycentricBound, NegativeVAloneIsAMiss) {
    const auto r = run(unit_triangle(), 0, make_ray({0.25f, -0.25f, 0}, {0, 0, 1}));
    EXPECT_EQ(r.result[0], BVH_F32_POS_INF) << "a miss returns t_num = +inf";
    EXPECT_EQ(r.result[1], BVH_F32_ONE) << "and t_den = 1";
}

TEST(OneBarycentricBound, NegativeUAloneIsAMiss) {
    const auto r = run(unit_triangle(), 0, make_ray({-0.25f, 0.25f, 0}, {0, 0, 1}));
    EXPECT_EQ(r.result[0], BVH_F32_POS_INF);
    EXPECT_EQ(r.result[1], BVH_F32_ONE);
}

TEST(OneBarycentricBound, WatertightVariantMissesTheSamePoints) {
    const ModelOptions watertight{TriangleTest::kWatertight};
    for (const auto& origin :
         {std::array<float, 3>{0.25f, -0.25f, 0}, std::array<float, 3>{-0.25f, 0.25f, 0}}) {
        const auto r = run(unit_triangle(), 0, make_ray(origin, {0, 0, 1}), nullptr, watertight);
        EXPECT_EQ(r.result[0], BVH_F32_POS_INF) << origin[0] << ", " << origin[1];
    }
    // The control inside the triangle hits with both tests.
    EXPECT_NE(run(unit_triangle(), 0, make_ray({0.25f, 0.25f, 0}, {0, 0, 1}), nullptr, watertight)
                  .result[0],
              BVH_F32_POS_INF);
}

}  // namespace
}  // namespace bvhsim::isa::test
