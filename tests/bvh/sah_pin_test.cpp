// The SAH cost of each built-in scene's BVH, pinned. The builder is deterministic (the image
// is byte-identical whatever the thread count), so its SAH cost is one number per scene; a
// change to the builder's cost function (a wrong surface area, a wrong bin split) moves it,
// while the comparison with Embree only bounds it within a factor.
//
// Measured with this test itself (it prints each cost) on the Release build
// (-ffp-contract=off). Re-pin only when the builder is changed on purpose (bins, split rule,
// collapse) or a scene generator changes, after checking that the Embree ratios
// (embree_reference_test.cpp) are not worse, and say so in the commit.
#include <gtest/gtest.h>

#include <cstdio>

#include "bvhsim/bvh/build_bvh.h"
#include "bvhsim/bvh/bvh_statistics.h"
#include "bvhsim/scene/scene_source.h"

namespace bvhsim::bvh {
namespace {

struct PinnedCost {
    const char* scene;
    double sah_cost;
};

// SAH cost with C_trav = C_tri = 1 (bvh_statistics.h), measured as described above.
constexpr PinnedCost kPinned[] = {
    {"cornell", 13.2304508331}, {"torus", 4.92282751794}, {"leaves", 6.69191293957},
    {"deep", 8.53875230453},    {"loft", 23.2946892453},
};

// Summation order is fixed, so the cost repeats to the last bit on one build; the tolerance
// only absorbs a different compiler's libm. A wrong area term moves a cost by a percent or more.
constexpr double kRelativeTolerance = 1e-9;  // the pins carry 12 digits: 1e-11 relative

TEST(SahPin, EachBuiltInSceneKeepsItsMeasuredSahCost) {
    for (const PinnedCost& pin : kPinned) {
        SCOPED_TRACE(pin.scene);
        const double cost =
            measure_bvh(build_bvh(scene::load_scene(pin.scene)).image.words).sah_cost;
        std::printf("%s: SAH cost %.12g\n", pin.scene, cost);
        EXPECT_NEAR(cost, pin.sah_cost, kRelativeTolerance * pin.sah_cost);
    }
}

}  // namespace
}  // namespace bvhsim::bvh
