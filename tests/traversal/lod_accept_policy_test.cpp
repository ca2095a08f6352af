// The host side of the LOD acceptance policies (traversal/include/bvhsim/traversal/
// lod_accept_policy.h; docs/lod_policies.md): names and their canonical spelling, bad input,
// the approxParams words a ray carries, and the per-ray random value's determinism.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "bvhsim/traversal/lod_accept_policy.h"
#include "bvhsim/traversal/ray_batches.h"

namespace bvhsim::traversal {
namespace {

TEST(AcceptPolicy, NamesParseToTheirCanonicalSpelling) {
    EXPECT_EQ(parse_accept_policy("paper").name(), "paper");
    EXPECT_EQ(parse_accept_policy("dither").name(), "dither:spread=0.5");
    EXPECT_EQ(parse_accept_policy("dither:spread=0.25").name(), "dither:spread=0.25");
    EXPECT_EQ(parse_accept_policy("distance").name(), "distance:at=entry");
    EXPECT_EQ(parse_accept_policy("distance:at=exit").name(), "distance:at=exit");
    EXPECT_EQ(parse_accept_policy("coverage").name(), "coverage:miss=pass");
    EXPECT_EQ(parse_accept_policy("coverage:miss=descend").name(), "coverage:miss=descend");
    EXPECT_EQ(parse_accept_policy("coverage").word(), BVH_LOD_POLICY_COVERAGE);
    EXPECT_EQ(parse_accept_policy("coverage:miss=descend").word(),
              BVH_LOD_POLICY_COVERAGE | BVH_LOD_POLICY_OPTION);
    EXPECT_EQ(parse_accept_policy("coverage").extra_test_cycles(), 1u);
    for (const char* name :
         {"paper", "dither:spread=0.1", "distance:at=exit", "coverage:miss=descend"})
        EXPECT_EQ(parse_accept_policy(parse_accept_policy(name).name()).name(), name);
}

TEST(AcceptPolicy, BadInputIsRejectedWithItsReason) {
    for (const char* bad :
         {"", "papers", "dither:spread=1.5", "dither:spread=-0.1", "dither:spread=x",
          "dither:at=exit", "distance:at=middle", "dither:spread", "paper:spread=0.5",
          "coverage:miss=maybe", "coverage:at=exit"})
        EXPECT_THROW(parse_accept_policy(bad), std::invalid_argument) << bad;
}

TEST(AcceptPolicy, ListsSplitAtCommasAndKeepParametersWithTheirPolicy) {
    const auto policies = parse_accept_policies("paper,dither:spread=0.2,distance:at=exit");
    ASSERT_EQ(policies.size(), 3u);
    EXPECT_EQ(policies[1].name(), "dither:spread=0.2");
    EXPECT_EQ(policies[2].name(), "distance:at=exit");
    EXPECT_THROW(parse_accept_policies("paper,paper"), std::invalid_argument);
    EXPECT_THROW(parse_accept_policies("dither,dither:spread=0.5"), std::invalid_argument)
        << "the same policy spelled twice";
}

TEST(AcceptPolicy, RaysCarryThePolicyWordParameterAndRandomValue) {
    BvhTraversalRay ray =
        traversal::make_ray({1, 2, 3}, {0, 0, 1}, 5.0f, ao_cone(30.0f), BVH_RAY_ANY_HIT);
    EXPECT_EQ(ray.flags, BVH_RAY_ANY_HIT | BVH_RAY_LOD) << "paper: no policy bits";
    EXPECT_EQ(ray.lod_random, 0u);
    EXPECT_EQ(ray.lod_param, 0.0f);
    ray = traversal::make_ray({1, 2, 3}, {0, 0, 1}, 5.0f,
                              ao_cone(30.0f, 0.0f, parse_accept_policy("distance:at=exit")), 0u);
    EXPECT_EQ((ray.flags >> BVH_RAY_POLICY_SHIFT) & BVH_LOD_POLICY_WORD_MASK,
              BVH_LOD_POLICY_DISTANCE | BVH_LOD_POLICY_OPTION);
    ray = traversal::make_ray({1, 2, 3}, {0, 0, 1}, 5.0f,
                              ao_cone(30.0f, 0.0f, parse_accept_policy("dither:spread=0.3")), 0u);
    EXPECT_EQ((ray.flags >> BVH_RAY_POLICY_SHIFT) & BVH_LOD_POLICY_WORD_MASK,
              BVH_LOD_POLICY_DITHER);
    EXPECT_EQ(ray.lod_param, 0.3f);
    EXPECT_EQ(ray.lod_random, ray_random(ray));
    // An exact ray (zero cone) carries no policy: the baseline instruction runs.
    ray = traversal::make_ray({1, 2, 3}, {0, 0, 1}, 5.0f,
                              ao_cone(0.0f, 0.0f, parse_accept_policy("dither")), 0u);
    EXPECT_EQ(ray.flags, 0u);
    EXPECT_EQ(ray.lod_random, 0u);
}

TEST(AcceptPolicy, TheRandomValueIsAFunctionOfTheRayAndSpreadsOverItsRange) {
    std::set<uint32_t> values;
    uint64_t high = 0;
    for (int i = 0; i < 4096; ++i) {
        const BvhTraversalRay ray =
            traversal::make_ray({0.001f * i, 0, 0}, {0, 1, 0}, 1.0f, ao_cone(10.0f), 0u);
        EXPECT_EQ(ray_random(ray), ray_random(ray));
        values.insert(ray_random(ray));
        high += ray_random(ray) >> 31;
    }
    EXPECT_GT(values.size(), 4090u);
    EXPECT_NEAR(static_cast<double>(high) / 4096.0, 0.5, 0.05) << "the top bit is fair";
}

}  // namespace
}  // namespace bvhsim::traversal
