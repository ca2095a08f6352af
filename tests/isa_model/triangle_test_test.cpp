// Triangle node rules of docs/instruction.md §7 (gpurt's emulation), the
// I/J swizzle (§7.3), the return modes (§7.1), the vertex slots of types 0..3 (§5.3), and the
// watertight model option (Woop, Benthin, Wald 2013).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "isa_test_util.h"

namespace bvhsim::isa::test {
namespace {

// The triangle (0,0,2) (1,0,2) (0,1,2); its right-hand normal is +z.
std::vector<uint32_t> unit_triangle(uint32_t id = BVH_TRIANGLE_ID_IDENTITY) {
    return triangle_node({0, 0, 2}, {1, 0, 2}, {0, 1, 2}, id);
}

TEST(TriangleTest, HitReturnsUndividedNumerators_7_1_and_7_2) {
    const auto r = run(unit_triangle(), 0, make_ray({0.25f, 0.25f, 0}, {0, 0, 1}));
    // t_den = (dir x e2) . e1 = -1, t_num = -2, i_num = j_num = -0.25: t = 2, u = v = 0.25.
    EXPECT_EQ(r.result, (Words4{bits(-2.0f), bits(-1.0f), bits(-0.25f), bits(-0.25f)}));
}

TEST(TriangleTest, FacingIsTheSignOfTDen_7_1_and_7_2) {
    // A ray against the right-hand normal has t_den >= 0 (front face); along it, t_den < 0.
    EXPECT_EQ(run(unit_triangle(), 0, make_ray({0.25f, 0.25f, 4}, {0, 0, -1})).result[1],
              bits(1.0f));
    EXPECT_EQ(run(unit_triangle(), 0, make_ray({0.25f, 0.25f, 0}, {0, 0, 1})).result[1],
              bits(-1.0f));
}

TEST(TriangleTest, MissReturnsInfAndOneAndKeepsBarycentrics_7_2) {
    const auto r = run(unit_triangle(), 0, make_ray({0.75f, 0.75f, 0}, {0, 0, 1}));
    EXPECT_EQ(r.result[0], BVH_F32_POS_INF);
    EXPECT_EQ(r.result[1], BVH_F32_ONE);
    EXPECT_EQ(r.result[2], bits(-0.75f)) << "i_num is left as computed on a miss";
    EXPECT_EQ(r.result[3], bits(-0.75f));
}

TEST(TriangleTest, BehindTheOriginIsAMiss_7_2) {
    EXPECT_EQ(run(unit_triangle(), 0, make_ray({0.25f, 0.25f, 3}, {0, 0, 1})).result[0],
              BVH_F32_POS_INF);
}

TEST(TriangleTest, EdgesAreInclusive_7_2) {
    // u = 0 exactly (on the edge a-c) and u + v = 1 exactly (on the edge b-c): hits.
    EXPECT_EQ(run(unit_triangle(), 0, make_ray({0, 0.5f, 0}, {0, 0, 1})).result[0], bits(-2.0f));
    EXPECT_EQ(run(unit_triangle(), 0, make_ray({0.5f, 0.5f, 0}, {0, 0, 1})).result[0], bits(-2.0f));
}

TEST(TriangleTest, RayExtentIsNotUsed_7_2) {
    EXPECT_EQ(run(unit_triangle(), 0, make_ray({0.25f, 0.25f, 0}, {0, 0, 1}, 1.0f)).result[0],
              bits(-2.0f));
}

TEST(TriangleTest, DegenerateTriangleHitsWithZeroDenominator_7_2) {
    // Collinear vertices: t_den = 0, every quotient is NaN or inf, the miss compares are false,
    // and the emulation reports a "hit" the shader rejects through t = t_num / 0.
    const auto r =
        run(triangle_node({0, 0, 2}, {1, 0, 2}, {2, 0, 2}), 0, make_ray({0.5f, 0, 0}, {0, 0, 1}));
    EXPECT_EQ(f32(r.result[1]), 0.0f);
    EXPECT_FALSE(std::isfinite(f32(r.result[0]) / f32(r.result[1])));
}

TEST(TriangleTest, NaNOperandsGiveNaNNotAMiss_7_2) {
    // NaN compares false, so NaN operands never take the miss path in the emulation; the
    // watertight variant rejects them (det is NaN).
    const auto emulated = run(unit_triangle(), 0, make_ray({kNaN, 0.25f, 0}, {0, 0, 1}));
    EXPECT_EQ(emulated.result[0], BVH_F32_CANONICAL_NAN) << "NaN result words are canonical";
    ModelOptions watertight{TriangleTest::kWatertight};
    const auto checked =
        run(unit_triangle(), 0, make_ray({kNaN, 0.25f, 0}, {0, 0, 1}), nullptr, watertight);
    EXPECT_EQ(checked.result[0], BVH_F32_POS_INF);
}

TEST(TriangleTest, SwizzleSelectsBarycentricsByIdByte_7_3) {
    // I_SRC = 0, J_SRC = 1: I = w0 = t_den - i - j = -0.5, J = w1 = i = -0.25.
    const auto r = run(unit_triangle(0u | (1u << 2)), 0, make_ray({0.25f, 0.25f, 0}, {0, 0, 1}));
    EXPECT_EQ(r.result[2], bits(-0.5f));
    EXPECT_EQ(r.result[3], bits(-0.25f));
    // A field value of 3 is undefined (§13 q8): this model returns +0.
    const auto three =
        run(unit_triangle(3u | (3u << 2)), 0, make_ray({0.25f, 0.25f, 0}, {0, 0, 1}));
    EXPECT_EQ(three.result[2], 0u);
    EXPECT_EQ(three.result[3], 0u);
}

TEST(TriangleTest, ReturnModeZeroGivesIdDwordAndHitStatus_7_1) {
    auto memory = unit_triangle(0x12345609u);
    BvhDescriptor desc = descriptor_for(memory);
    desc.triangle_return_mode = 0;
    const auto hit = run(memory, 0, make_ray({0.25f, 0.25f, 0}, {0, 0, 1}), &desc);
    EXPECT_EQ(hit.result, (Words4{bits(-2.0f), bits(-1.0f), 0x12345609u, 1u}));
    const auto miss = run(memory, 0, make_ray({0.75f, 0.75f, 0}, {0, 0, 1}), &desc);
    EXPECT_EQ(miss.result, (Words4{BVH_F32_POS_INF, BVH_F32_ONE, 0x12345609u, 0u}));
}

TEST(TriangleTest, TypesSelectRraVertexSlots_5_3) {
    // Five distinct vertex slots; type t must test the triangle (V[a], V[b], V[c]) of RRA's
    // table {0x210, 0x231, 0x432, 0x042}, with the ID byte of type t.
    const float v[5][3] = {{0, 0, 2}, {1, 0, 2}, {0, 1, 2}, {1, 1, 3}, {0, 2, 4}};
    BvhTriangleNode node{};
    std::memcpy(node.v, v, sizeof v);
    node.triangle_id = 0x09090909u;
    std::vector<uint32_t> memory(16);
    std::memcpy(memory.data(), &node, sizeof node);
    const uint32_t slots[4][3] = {{0, 1, 2}, {1, 3, 2}, {2, 3, 4}, {2, 4, 0}};
    for (uint32_t type = 0; type < 4; ++type) {
        const auto* a = v[slots[type][0]];
        const auto* b = v[slots[type][1]];
        const auto* c = v[slots[type][2]];
        const float centre[3] = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3,
                                 (a[2] + b[2] + c[2]) / 3};
        const BvhRay ray = make_ray({centre[0], centre[1], -1}, {0, 0, 1});
        const auto expected =
            run(triangle_node({a[0], a[1], a[2]}, {b[0], b[1], b[2]}, {c[0], c[1], c[2]}), 0, ray);
        EXPECT_EQ(run(memory, type, ray).result, expected.result) << "type " << type;
        EXPECT_NE(expected.result[0], BVH_F32_POS_INF) << "type " << type;
    }
}

TEST(TriangleTest, WatertightAgreesWithEmulationOnClearHits) {
    // Away from edges both variants hit with the same t, barycentrics and facing (to a few ulp).
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(0.1f, 0.9f);
    ModelOptions watertight{TriangleTest::kWatertight};
    for (int i = 0; i < 2000; ++i) {
        const float u = unit(random) * 0.5f, w = unit(random) * 0.5f;
        const float sign = (i % 2) ? 1.0f : -1.0f;
        const BvhRay ray =
            make_ray({u, w, sign * -1.0f + 2.0f}, {0.01f * unit(random), 0.02f, sign});
        const auto a = run(unit_triangle(), 0, ray);
        const auto b = run(unit_triangle(), 0, ray, nullptr, watertight);
        ASSERT_NE(a.result[0], BVH_F32_POS_INF);
        ASSERT_NE(b.result[0], BVH_F32_POS_INF);
        EXPECT_EQ(a.result[1] >> 31, b.result[1] >> 31) << "same facing";
        const float ta = f32(a.result[0]) / f32(a.result[1]),
                    tb = f32(b.result[0]) / f32(b.result[1]);
        EXPECT_NEAR(ta, tb, 1e-5f);
        EXPECT_NEAR(f32(a.result[2]) / f32(a.result[1]), f32(b.result[2]) / f32(b.result[1]),
                    1e-5f);
        EXPECT_NEAR(f32(a.result[3]) / f32(a.result[1]), f32(b.result[3]) / f32(b.result[1]),
                    1e-5f);
    }
}

// A fan of triangles around a centre vertex; rays aimed at points on the shared spokes and
// at the shared centre vertex from random origins. A ray through the fan's interior must hit
// at least one triangle.
struct FanResult {
    int rays = 0, misses = 0;
};

FanResult shoot_at_fan(const ModelOptions& options) {
    constexpr int kTriangles = 12;
    const std::array<float, 3> centre{0.3f, -0.2f, 5.0f};
    std::vector<std::array<float, 3>> rim;
    for (int k = 0; k < kTriangles; ++k) {
        const double angle = 2.0 * M_PI * k / kTriangles + 0.1;
        rim.push_back({centre[0] + static_cast<float>(std::cos(angle) * 1.7),
                       centre[1] + static_cast<float>(std::sin(angle) * 1.3),
                       centre[2] + static_cast<float>(0.4 * std::sin(3 * angle))});
    }
    std::vector<std::vector<uint32_t>> nodes;
    for (int k = 0; k < kTriangles; ++k)
        nodes.push_back(triangle_node(centre, rim[k], rim[(k + 1) % kTriangles]));
    std::mt19937 random(2013);
    std::uniform_real_distribution<float> spread(-3.0f, 3.0f), along(0.0f, 0.95f);
    FanResult out;
    for (int i = 0; i < 20000; ++i) {
        const int spoke = i % kTriangles;
        const float s = (i % 10 == 0) ? 0.0f : along(random);  // s = 0: the shared centre vertex
        std::array<float, 3> target,
            origin{spread(random), spread(random), (i % 3 == 0) ? 9.0f : 0.0f}, dir;
        for (int a = 0; a < 3; ++a) {
            target[a] = centre[a] + s * (rim[spoke][a] - centre[a]);
            dir[a] = target[a] - origin[a];
        }
        const BvhRay ray = make_ray(origin, dir);
        bool hit = false;
        for (const auto& node : nodes) {
            const auto r = run(node, 0, ray, nullptr, options);
            const float t = f32(r.result[0]) / f32(r.result[1]);
            hit = hit || (std::isfinite(t) && t > 0.0f);
        }
        ++out.rays;
        out.misses += hit ? 0 : 1;
    }
    return out;
}

TEST(TriangleTest, SharedEdgesAndVerticesOfAFan) {
    const FanResult emulation = shoot_at_fan({TriangleTest::kEmulation});
    const FanResult watertight = shoot_at_fan({TriangleTest::kWatertight});
    std::printf(
        "triangle fan: %d rays through shared edges and vertices; misses: emulation "
        "(Moller-Trumbore) %d, "
        "watertight %d\n",
        emulation.rays, emulation.misses, watertight.misses);
    RecordProperty("emulation_misses", emulation.misses);
    RecordProperty("watertight_misses", watertight.misses);
    EXPECT_EQ(watertight.misses, 0);
}

}  // namespace
}  // namespace bvhsim::isa::test
