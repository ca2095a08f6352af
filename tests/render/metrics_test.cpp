// Error metrics, heatmaps and images against hand-computed values on tiny images.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "bvhsim/render/heatmap.h"
#include "bvhsim/render/image.h"
#include "bvhsim/render/metrics.h"

namespace bvhsim::render {
namespace {

TEST(Metrics, HandComputedTwoPixels) {
    Image ref(2, 1), test(2, 1);
    ref.pixels = {glm::vec3(1.0f), glm::vec3(0.0f)};
    test.pixels = {glm::vec3(0.5f), glm::vec3(0.1f)};
    const ErrorMetrics m = compare_images(ref, test, 0.01);
    // Squared errors: 0.25 x 3 channels, 0.01 x 3 channels (0.1f rounds, hence the tolerance).
    EXPECT_NEAR(m.rmse, std::sqrt((0.25 + 0.01) / 2.0), 1e-7);
    EXPECT_NEAR(m.relmse, (0.25 / 1.01 + 0.01 / 0.01) / 2.0, 1e-6);
    EXPECT_EQ(m.relmse_eps, 0.01);
}

TEST(Metrics, IdenticalImagesHaveZeroError) {
    Image a(3, 2, glm::vec3(0.3f, 0.7f, 2.0f));
    const ErrorMetrics m = compare_images(a, a);
    EXPECT_EQ(m.rmse, 0.0);
    EXPECT_EQ(m.relmse, 0.0);
    const Image d = difference_image(a, a);
    for (const auto& p : d.pixels) EXPECT_EQ(p, glm::vec3(0.0f));
}

TEST(Metrics, EpsilonKeepsBlackReferenceFinite) {
    Image ref(1, 1, glm::vec3(0.0f)), test(1, 1, glm::vec3(1.0f));
    EXPECT_DOUBLE_EQ(compare_images(ref, test, 0.5).relmse, 2.0);  // 1 / (0 + 0.5)
}

TEST(Metrics, SizeMismatchThrows) {
    EXPECT_THROW(compare_images(Image(2, 2), Image(2, 3)), std::invalid_argument);
}

TEST(Metrics, DifferenceSignColours) {
    Image ref(2, 1, glm::vec3(0.5f)), test(2, 1);
    test.pixels = {glm::vec3(1.0f), glm::vec3(0.0f)};
    const Image d = difference_image(ref, test);
    EXPECT_GT(d.pixels[0].r, 0.9f);  // brighter: red
    EXPECT_EQ(d.pixels[0].b, 0.0f);
    EXPECT_GT(d.pixels[1].b, 0.9f);  // darker: blue
    EXPECT_EQ(d.pixels[1].r, 0.0f);
}

TEST(Heatmap, ScaleIsThe99thPercentileAndShared) {
    std::vector<uint64_t> counts(100);
    for (size_t i = 0; i < counts.size(); ++i) counts[i] = i;
    EXPECT_EQ(heatmap_scale(counts), 99.0);
    EXPECT_EQ(heatmap_scale(std::vector<uint64_t>(4, 0)), 1.0);
    const Image h = heatmap_image({0, 50, 1000}, 3, 1, 100.0);
    EXPECT_EQ(h.pixels[0], inferno(0.0f));
    EXPECT_EQ(h.pixels[1], inferno(0.5f));
    EXPECT_EQ(h.pixels[2], inferno(1.0f));  // clamped
}

TEST(Images, SrgbEncodingAndRoundTrip) {
    EXPECT_EQ(linear_to_srgb(0.0f), 0.0f);
    EXPECT_EQ(linear_to_srgb(1.0f), 1.0f);
    EXPECT_NEAR(linear_to_srgb(0.5f), 0.7354f, 1e-3f);
    EXPECT_EQ(linear_to_srgb(std::nanf("")), 0.0f);
    const auto dir = std::filesystem::path(BVHSIM_BINARY_DIR) / "test_tmp" / "render_images";
    std::filesystem::create_directories(dir);
    Image image(4, 2, glm::vec3(0.25f, 0.5f, 4.0f));
    write_exr(image, (dir / "a.exr").string());
    const Image back = read_image((dir / "a.exr").string());
    ASSERT_EQ(back.width, 4);
    EXPECT_EQ(back.pixels[5], image.pixels[5]);  // exact in half precision
    write_png(image, (dir / "a.png").string());
    EXPECT_NEAR(read_image((dir / "a.png").string()).pixels[0].g, 0.5f, 0.01f);
}

}  // namespace
}  // namespace bvhsim::render
