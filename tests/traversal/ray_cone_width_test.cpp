// The cone's radius accumulates along a path (paper §3.2: w_next = w + t tan(theta)); a
// propagation that starts from radius 0 cannot tell accumulation from replacement, so these
// start from a radius that is already open.
#include <gtest/gtest.h>

#include <cmath>

#include "bvhsim/traversal/ray_cone.h"

namespace bvhsim::traversal {
namespace {

TEST(RayConeWidth, PropagationAddsToTheRadiusAtTheOrigin) {
    const RayCone ao = ao_cone(45.0f, 0.5f);  // tan 45 deg = 1, radius 0.5 at the origin
    ASSERT_EQ(ao.tan_theta, 1.0f);
    EXPECT_EQ(propagate(ao, 2.0f).width, 2.5f) << "0.5 + 2 * 1";
}

TEST(RayConeWidth, SegmentsOfAPathAddUp) {
    // Two diffuse bounces open T = 30 deg; three segments of 1, 2 and 4 give 7 tan(30 deg),
    // added one segment at a time in fp32, as the renderers do.
    const LodPolicy policy;
    RayCone cone = scatter(scatter(camera_cone(), true, policy), true, policy);
    const float tan30 = cone.tan_theta;
    ASSERT_GT(tan30, 0.5f);
    float expected = 0.0f;
    for (float segment : {1.0f, 2.0f, 4.0f}) {
        cone = propagate(cone, segment);
        expected = expected + segment * tan30;
        EXPECT_EQ(cone.width, expected) << "after a segment of " << segment;
    }
    EXPECT_NEAR(cone.width, 7.0f * tan30, 1e-5f);
}

TEST(RayConeWidth, ASpecularVertexKeepsTheAccumulatedRadiusGrowing) {
    const LodPolicy policy;
    RayCone cone = propagate(scatter(camera_cone(), true, policy), 3.0f);
    const float after_first = cone.width;
    ASSERT_GT(after_first, 0.0f);
    cone = propagate(scatter(cone, /*diffuse=*/false, policy), 3.0f);
    EXPECT_EQ(cone.width, after_first + 3.0f * cone.tan_theta);
}

TEST(RayConeWidth, NonPositiveOrInfiniteDistanceLeavesTheRadius) {
    const RayCone ao = ao_cone(45.0f, 0.5f);
    EXPECT_EQ(propagate(ao, 0.0f).width, 0.5f);
    EXPECT_EQ(propagate(ao, -1.0f).width, 0.5f);
    EXPECT_EQ(propagate(ao, INFINITY).width, 0.5f) << "a miss has no segment end";
}

}  // namespace
}  // namespace bvhsim::traversal
