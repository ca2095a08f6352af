// The acceptance policies of image_bvh_intersect_ray_lod (docs/lod_policies.md,
// isa_model/core/bvh_lod_policy_reference.h): the paper's rule bit for bit, the dithered
// threshold's limits, the distance variants on a box whose distances are known, T = 0 exact for
// every policy, the coverage proxy's draw, and the tuned instruction equal to the reference form
// under each.
#include <gtest/gtest.h>

#include <random>

#include "bvh_intersect.h"
#include "isa_test_util.h"

namespace bvhsim::isa::test {
namespace {

InstructionResult run_policy(const std::vector<uint32_t>& memory, const BvhRay& ray,
                             const BvhLodOperands& lod) {
    const BvhDescriptor d = descriptor_for(memory);
    const InstructionResult out = image_bvh_intersect_ray_lod(memory, d, {5, ray}, lod, {});
    EXPECT_EQ(out, run_reference(memory, 5, ray, d, &lod, {}))
        << "the tuned instruction and its reference form disagree under policy " << lod.policy;
    return out;
}

BvhLodOperands operands(float tan, float width, uint32_t policy, float param = 0.0f,
                        uint32_t random = 0u) {
    return {tan, width, policy, param, random};
}

// A box at x in [4, 6], y, z in [-1, 1], on the ray along +x from 0: |d| = sqrt(12) = 3.464,
// |c| = 5, t_enter = 4, t_exit = 6.
std::vector<uint32_t> box_ahead() {
    return box32_node({{{4, -1, -1}, {6, 1, 1}}}, {13, 21, 29, 37});
}
const BvhRay kAlongX = make_ray({0, 0, 0}, {1, 0, 0});

bool accepted(const InstructionResult& r) {
    return r.result[0] == 13u && bvh_approx_accepted(r.approx[0]) != 0u;
}

struct RandomCase {
    std::vector<uint32_t> memory;
    BvhRay ray;
    float tan, width;
};

RandomCase random_case(std::mt19937& random) {
    std::uniform_real_distribution<float> coordinate(-10, 10), size(0, 3), tan(0, 4);
    std::vector<Box> boxes;
    for (int k = 0; k < 4; ++k) {
        Box box;
        for (int a = 0; a < 3; ++a) {
            box.min[a] = coordinate(random);
            box.max[a] = box.min[a] + size(random);
        }
        boxes.push_back(box);
    }
    // Aimed near child 0's centre, so that most cases hit a child and many accept.
    const std::array<float, 3> origin{coordinate(random), coordinate(random), coordinate(random)};
    std::array<float, 3> dir;
    for (int a = 0; a < 3; ++a)
        dir[a] = (boxes[0].min[a] + boxes[0].max[a]) * 0.5f - origin[a] + 0.1f * size(random);
    return {box32_node(boxes), make_ray(origin, dir), tan(random),
            random() % 4 == 0 ? size(random) * 0.1f : 0.0f};
}

TEST(LodPolicy, ZeroSpreadDitherGivesThePapersWordsForEveryRandomValue) {
    std::mt19937 random(7);
    int accepts = 0;
    for (int i = 0; i < 4000; ++i) {
        const RandomCase c = random_case(random);
        const auto paper = run_lod(c.memory, 5, c.ray, c.tan, c.width);
        const auto dither = run_policy(
            c.memory, c.ray,
            operands(c.tan, c.width, BVH_LOD_POLICY_DITHER, 0.0f, static_cast<uint32_t>(random())));
        ASSERT_EQ(dither, paper) << "case " << i;
        for (uint32_t word : paper.approx) accepts += static_cast<int>(bvh_approx_accepted(word));
    }
    EXPECT_GT(accepts, 500) << "the cases must exercise acceptance";
}

TEST(LodPolicy, ThePaperPolicyWordIsTheRuleOfTheExtension) {
    std::mt19937 random(8);
    for (int i = 0; i < 2000; ++i) {
        const RandomCase c = random_case(random);
        const auto with_word = run_policy(
            c.memory, c.ray, operands(c.tan, c.width, BVH_LOD_POLICY_PAPER, 0.7f, random()));
        ASSERT_EQ(with_word, run_lod(c.memory, 5, c.ray, c.tan, c.width)) << "case " << i;
    }
}

// The threshold is 2 |c| tan = 10 tan; the dithered one 10 tan (1 + s (2u - 1)).
TEST(LodPolicy, DitherScalesTheThresholdBetweenItsLimits) {
    const float tan = 0.3f;  // paper: 3.0 < 3.464, rejected
    EXPECT_FALSE(accepted(run_lod(box_ahead(), 5, kAlongX, tan, 0.0f)));
    const uint32_t top = 0xffffffffu;  // u = 1 - 2^-24: factor 1 + s (1 - 2^-23)
    EXPECT_TRUE(accepted(
        run_policy(box_ahead(), kAlongX, operands(tan, 0, BVH_LOD_POLICY_DITHER, 0.5f, top))));
    EXPECT_FALSE(accepted(
        run_policy(box_ahead(), kAlongX, operands(tan, 0, BVH_LOD_POLICY_DITHER, 0.1f, top))))
        << "3.3 < 3.464: a spread of 0.1 cannot reach it";
    const float wide = 0.5f;  // paper: 5.0, accepted
    EXPECT_TRUE(accepted(run_lod(box_ahead(), 5, kAlongX, wide, 0.0f)));
    EXPECT_FALSE(accepted(
        run_policy(box_ahead(), kAlongX, operands(wide, 0, BVH_LOD_POLICY_DITHER, 1.0f, 0u))))
        << "s = 1, u = 0: the threshold is 0";
    EXPECT_TRUE(accepted(
        run_policy(box_ahead(), kAlongX, operands(wide, 0, BVH_LOD_POLICY_DITHER, 0.25f, 0u))))
        << "s = 0.25, u = 0: 3.75 > 3.464";
    // u = 1/2 (random = 2^31) is the paper's threshold for every spread.
    for (float s : {0.0f, 0.3f, 1.0f})
        EXPECT_FALSE(accepted(run_policy(box_ahead(), kAlongX,
                                         operands(tan, 0, BVH_LOD_POLICY_DITHER, s, 1u << 31))));
}

// The fraction of random values that accept is the fraction of u whose factor reaches |d| /
// (10 tan): for tan = 0.3, s = 0.5 it is u > (3.464 / 3 - 0.5) / 1 = 0.655, about 34.5 %.
TEST(LodPolicy, DitherAcceptsTheShareOfRaysItsSpreadPredicts) {
    std::mt19937 random(9);
    int accepts = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i)
        accepts += accepted(run_policy(box_ahead(), kAlongX,
                                       operands(0.3f, 0, BVH_LOD_POLICY_DITHER, 0.5f, random())));
    const double expected = 1.0 - ((std::sqrt(12.0) / 3.0 - 1.0) / (2.0 * 0.5) + 0.5);
    EXPECT_NEAR(static_cast<double>(accepts) / n, expected, 0.01);
}

TEST(LodPolicy, DistanceTakesTheConesWidthAtEntryOrExit) {
    const uint32_t entry = BVH_LOD_POLICY_DISTANCE;
    const uint32_t exit = BVH_LOD_POLICY_DISTANCE | BVH_LOD_POLICY_OPTION;
    // tan = 0.3: entry 2.4, centre 3.0, exit 3.6 against |d| = 3.464.
    EXPECT_FALSE(accepted(run_policy(box_ahead(), kAlongX, operands(0.3f, 0, entry))));
    EXPECT_TRUE(accepted(run_policy(box_ahead(), kAlongX, operands(0.3f, 0, exit))));
    // tan = 0.4: entry 3.2, centre 4.0, exit 4.8.
    EXPECT_TRUE(accepted(run_lod(box_ahead(), 5, kAlongX, 0.4f, 0.0f)));
    EXPECT_FALSE(accepted(run_policy(box_ahead(), kAlongX, operands(0.4f, 0, entry))));
    // tan = 0.45: entry 3.6.
    EXPECT_TRUE(accepted(run_policy(box_ahead(), kAlongX, operands(0.45f, 0, entry))));
    // The distance is t |dir|: a direction of length 2 halves t, not the distance.
    const BvhRay doubled = make_ray({0, 0, 0}, {2, 0, 0});
    EXPECT_FALSE(accepted(run_policy(box_ahead(), doubled, operands(0.3f, 0, entry))));
    EXPECT_TRUE(accepted(run_policy(box_ahead(), doubled, operands(0.3f, 0, exit))));
}

TEST(LodPolicy, AZeroConeIsExactUnderEveryPolicy) {
    std::mt19937 random(10);
    const uint32_t policies[] = {
        BVH_LOD_POLICY_PAPER,    BVH_LOD_POLICY_DITHER,
        BVH_LOD_POLICY_DISTANCE, BVH_LOD_POLICY_DISTANCE | BVH_LOD_POLICY_OPTION,
        BVH_LOD_POLICY_COVERAGE, BVH_LOD_POLICY_COVERAGE | BVH_LOD_POLICY_OPTION};
    for (int i = 0; i < 2000; ++i) {
        RandomCase c = random_case(random);
        const auto baseline = run(c.memory, 5, c.ray);
        for (uint32_t policy : policies) {
            const auto r = run_policy(c.memory, c.ray, operands(0, 0, policy, 1.0f, random()));
            ASSERT_EQ(r.result, baseline.result);
            for (uint32_t word : r.approx) ASSERT_EQ(bvh_approx_accepted(word), 0u) << policy;
        }
    }
}

TEST(LodPolicy, AnUnknownPolicyAcceptsNothing) {
    EXPECT_TRUE(accepted(run_lod(box_ahead(), 5, kAlongX, 1.0f, 0.0f)));
    EXPECT_FALSE(accepted(run_policy(box_ahead(), kAlongX, operands(1.0f, 0, 0xfu))));
}

// The coverage proxy (docs/lod_policies.md §6) on box_ahead's child 0 (pointer 13), entered
// through its x face along +x: the instruction and its reference form on a coverage table.
struct CoverageRun {
    uint32_t approx;
    uint32_t result;
};
CoverageRun run_coverage(uint32_t entry, uint32_t policy, uint32_t random, float tan = 0.5f) {
    const std::vector<uint32_t> memory = box_ahead();
    std::vector<uint32_t> table(64, 0u);
    table[bvh_coverage_entry_word(13u)] = entry;
    const BvhNodeMemory nodes{memory.data(), memory.size(), table.data(), table.size()};
    const BvhDescriptor d = descriptor_for(memory);
    const BvhLodOperands lod = operands(tan, 0, policy, 0.0f, random);
    uint32_t result[4], approx[4], ref_result[4], ref_approx[4];
    bvh_intersect(&nodes, &d, 5u, &kAlongX, &lod, 1, 0u, result, approx);
    bvh_intersect_reference(&nodes, &d, 5u, &kAlongX, &lod, 1, 0u, ref_result, ref_approx);
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(result[i], ref_result[i]);
        EXPECT_EQ(approx[i], ref_approx[i]) << "the tuned and reference forms disagree";
    }
    EXPECT_EQ(result[0], 13u);
    return {approx[0], result[0]};
}
constexpr uint32_t kPass = BVH_LOD_POLICY_COVERAGE;
constexpr uint32_t kDescend = BVH_LOD_POLICY_COVERAGE | BVH_LOD_POLICY_OPTION;

TEST(LodPolicy, CoverageFullAlwaysHitsAndZeroNeverHits) {
    const uint32_t paper_word = run_lod(box_ahead(), 5, kAlongX, 0.5f, 0.0f).approx[0];
    ASSERT_TRUE(bvh_approx_proxy_hit(paper_word));
    std::mt19937 random(11);
    for (int i = 0; i < 3000; ++i) {
        const uint32_t r = static_cast<uint32_t>(random());
        // Only the entry face's byte (x: bits 7..0) counts.
        EXPECT_EQ(run_coverage(0x000000ffu, kPass, r).approx, paper_word);
        EXPECT_EQ(run_coverage(0x000000ffu, kDescend, r).approx, paper_word);
        const uint32_t pass = run_coverage(0x00ffff00u, kPass, r).approx;
        ASSERT_TRUE(bvh_approx_passed(pass)) << "coverage 0 never hits: passed by";
        EXPECT_FALSE(bvh_approx_proxy_hit(pass));
        EXPECT_EQ(bvh_approx_distance(pass), bvh_approx_distance(paper_word));
        const uint32_t descend = run_coverage(0x00ffff00u, kDescend, r).approx;
        EXPECT_FALSE(bvh_approx_accepted(descend)) << "coverage 0, miss=descend: pushed";
        EXPECT_TRUE(bvh_approx_coverage_drawn(descend)) << "marked as drawn";
        EXPECT_EQ(bvh_approx_axis(descend), 3u);
    }
}

TEST(LodPolicy, CoverageHitsWithTheProbabilityOfItsByte) {
    std::mt19937 random(12);
    for (uint32_t byte : {1u, 64u, 128u, 254u}) {
        int hits = 0;
        const int n = 20000;
        for (int i = 0; i < n; ++i)
            hits += bvh_approx_proxy_hit(run_coverage(byte, kPass, random()).approx) ? 1 : 0;
        EXPECT_NEAR(static_cast<double>(hits) / n, byte / 255.0, 0.012) << byte;
    }
    // One ray's draws at two children are independent: the pointer is mixed into the value.
    int both = 0, first = 0;
    for (uint32_t r = 0; r < 20000; ++r) {
        const bool a = bvh_lod_coverage_draw(r * 2654435761u, 13u, 128u) != 0u;
        const bool b = bvh_lod_coverage_draw(r * 2654435761u, 21u, 128u) != 0u;
        first += a;
        both += a && b;
    }
    EXPECT_NEAR(static_cast<double>(both) / 20000, 0.25, 0.015);
    EXPECT_NEAR(static_cast<double>(first) / 20000, 128.0 / 255.0, 0.015);
}

TEST(LodPolicy, CoverageRejectedBySizeOrAZeroConeDrawsNothing) {
    // tan = 0.3 fails the paper's size test: the word is the paper's, with no draw.
    const uint32_t small = run_coverage(0u, kPass, 123u, 0.3f).approx;
    EXPECT_EQ(small, run_lod(box_ahead(), 5, kAlongX, 0.3f, 0.0f).approx[0]);
    EXPECT_FALSE(bvh_approx_coverage_drawn(small));
    for (uint32_t policy : {kPass, kDescend}) {
        const uint32_t zero = run_coverage(0u, policy, 99u, 0.0f).approx;
        EXPECT_EQ(zero, run_lod(box_ahead(), 5, kAlongX, 0.0f, 0.0f).approx[0]) << "T = 0 exact";
        EXPECT_FALSE(bvh_approx_coverage_drawn(zero));
    }
}

TEST(LodPolicy, CoverageWithoutATableIsThePapersOpaqueProxy) {
    std::mt19937 random(13);
    for (int i = 0; i < 2000; ++i) {
        const RandomCase c = random_case(random);
        const auto r = run_policy(c.memory, c.ray, operands(c.tan, c.width, kPass, 0.0f, random()));
        ASSERT_EQ(r, run_lod(c.memory, 5, c.ray, c.tan, c.width)) << "case " << i;
    }
}

}  // namespace
}  // namespace bvhsim::isa::test
