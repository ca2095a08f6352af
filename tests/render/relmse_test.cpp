// relMSE = mean over pixels and channels of (t - r)^2 / (r^2 + eps) (Rousselle et al. 2011, as
// the paper's error figures use it). References of 0 and 1, where r^2 = r, cannot tell r^2
// from r; these use other values.
#include <gtest/gtest.h>

#include "bvhsim/render/image.h"
#include "bvhsim/render/metrics.h"

namespace bvhsim::render {
namespace {

TEST(RelMse, DividesByTheSquaredReference) {
    Image ref(1, 1), test(1, 1);
    ref.pixels = {glm::vec3(0.5f)};
    test.pixels = {glm::vec3(1.0f)};
    // Every channel: 0.25 / (0.25 + 0.01).
    EXPECT_NEAR(compare_images(ref, test, 0.01).relmse, 0.25 / 0.26, 1e-12);
}

TEST(RelMse, AveragesOverChannels) {
    Image ref(1, 1), test(1, 1);
    ref.pixels = {glm::vec3(2.0f, 0.5f, 4.0f)};
    test.pixels = {glm::vec3(3.0f, 0.5f, 2.0f)};
    // (1 / (4 + 0.01) + 0 + 4 / (16 + 0.01)) / 3.
    EXPECT_NEAR(compare_images(ref, test, 0.01).relmse, (1.0 / 4.01 + 4.0 / 16.01) / 3.0, 1e-12);
}

}  // namespace
}  // namespace bvhsim::render
