// Camera and AO ray batches generated in pieces (first_pixel) equal the batch generated in one
// call.
#include <gtest/gtest.h>

#include <cstring>

#include "bvhsim/traversal/ray_batches.h"

namespace bvhsim::traversal {
namespace {

std::vector<SurfacePoint> points(size_t count) {
    std::vector<SurfacePoint> out(count);
    for (size_t i = 0; i < count; ++i) {
        out[i].position = glm::vec3(static_cast<float>(i), 1.0f, 2.0f);
        out[i].normal = glm::normalize(glm::vec3(0.1f * static_cast<float>(i % 7), 1.0f, 0.3f));
        out[i].valid = i % 5 != 3;  // some camera rays missed
    }
    return out;
}

bool same_bits(const std::vector<BvhTraversalRay>& a, const std::vector<BvhTraversalRay>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0);
}

TEST(AoRays, PiecesWithTheirFirstPixelGiveTheWholeBatch) {
    const std::vector<SurfacePoint> all = points(103);
    AoSettings settings;
    settings.rays_per_hit = 3;
    settings.angle_degrees = 20.0f;
    const RandomKey key{5, 0, 0, 1};
    const auto whole = ao_rays(all, settings, 10.0f, key);
    std::vector<BvhTraversalRay> joined;
    for (size_t first = 0; first < all.size(); first += 17) {
        const size_t count = std::min<size_t>(17, all.size() - first);
        const auto piece = ao_rays(std::span(all).subspan(first, count), settings, 10.0f, key,
                                   nullptr, static_cast<uint32_t>(first));
        joined.insert(joined.end(), piece.begin(), piece.end());
    }
    EXPECT_TRUE(same_bits(joined, whole));
    // Without its first pixel a later piece repeats the first piece's random directions.
    const auto shifted = ao_rays(std::span(all).subspan(17, 17), settings, 10.0f, key);
    // Points 0..16 hold 14 valid points, 17..33 hold 13.
    const std::vector<BvhTraversalRay> expected(whole.begin() + 14 * 3, whole.begin() + 27 * 3);
    ASSERT_EQ(shifted.size(), expected.size());
    EXPECT_FALSE(same_bits(shifted, expected));
}

TEST(CameraRays, PiecesOfPixelsGiveTheWholeBatch) {
    scene::Camera camera;
    camera.position = glm::vec3(0.5f, 1.0f, 3.0f);
    camera.look_direction = glm::vec3(0.0f, -0.2f, -1.0f);
    const RandomKey key{3, 0, 0, 0};
    const auto whole = camera_rays(camera, 37, 11, key);  // 407 pixels
    ASSERT_EQ(whole.size(), 407u);
    std::vector<BvhTraversalRay> joined;
    for (size_t first = 0; first < whole.size(); first += 64) {
        const auto piece = camera_rays(camera, 37, 11, key, true, first, 64);
        EXPECT_EQ(piece.size(), std::min<size_t>(64, whole.size() - first));
        joined.insert(joined.end(), piece.begin(), piece.end());
    }
    EXPECT_TRUE(same_bits(joined, whole));
    EXPECT_TRUE(camera_rays(camera, 37, 11, key, true, 407, 10).empty());  // past the image
    EXPECT_FALSE(same_bits(camera_rays(camera, 37, 11, key, true, 64, 64),
                           camera_rays(camera, 37, 11, key, true, 0, 64)));
}

}  // namespace
}  // namespace bvhsim::traversal
