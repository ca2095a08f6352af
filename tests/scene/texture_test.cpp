// Tests of texture sampling (scene/src/texture.cpp).
#include <gtest/gtest.h>

#include "bvhsim/scene/texture.h"

namespace bvhsim::scene {
namespace {

Texture two_by_two() {
    Texture t;
    t.width = t.height = 2;
    t.srgb = false;
    t.rgba8 = {0, 0, 0, 255, 255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255};
    return t;
}

TEST(Texture, TexelsWrapAndSampleBilinearly) {
    const Texture t = two_by_two();
    EXPECT_EQ(t.texel(1, 0), glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(t.texel(3, 2), glm::vec4(1, 0, 0, 1));  // REPEAT wrapping
    EXPECT_EQ(t.texel(-1, 1), glm::vec4(0, 0, 1, 1));
    EXPECT_EQ(t.sample({0.25f, 0.25f}), glm::vec4(0, 0, 0, 1));  // a texel centre
    const glm::vec4 middle = t.sample({0.5f, 0.5f});
    EXPECT_FLOAT_EQ(middle.x, 0.25f);
    EXPECT_FLOAT_EQ(middle.y, 0.25f);
    EXPECT_FLOAT_EQ(middle.z, 0.25f);
}

TEST(Texture, SrgbTexelsAreLinearised) {
    Texture t = two_by_two();
    t.rgba8[4] = 128;
    t.srgb = true;
    EXPECT_NEAR(t.texel(1, 0).x, 0.2158f, 1e-3f);
    EXPECT_FLOAT_EQ(srgb_to_linear(1.0f), 1.0f);
    EXPECT_FLOAT_EQ(srgb_to_linear(0.0f), 0.0f);
}

}  // namespace
}  // namespace bvhsim::scene
