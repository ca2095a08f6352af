// The sRGB transfer function's linear segment near black (IEC 61966-2-1: 12.92 x below
// 0.0031308), which a test at mid-grey never reaches, and its continuity at the knee.
#include <gtest/gtest.h>

#include <cmath>

#include "bvhsim/render/image.h"

namespace bvhsim::render {
namespace {

TEST(SrgbEncoding, DarkValuesUseTheLinearSegment) {
    EXPECT_NEAR(linear_to_srgb(0.001f), 0.01292f, 1e-7f);
    EXPECT_NEAR(linear_to_srgb(0.003f), 0.03876f, 1e-7f);
}

TEST(SrgbEncoding, TheTwoSegmentsMeetAtTheKnee) {
    const float knee = 0.0031308f;
    EXPECT_NEAR(linear_to_srgb(knee), linear_to_srgb(std::nextafter(knee, 1.0f)), 1e-6f);
}

}  // namespace
}  // namespace bvhsim::render
