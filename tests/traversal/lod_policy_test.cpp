// The LOD policy (paper §2.2, §3.2) and stochastic material sampling at proxies (paper §2.2,
// docs/traversal.md §2-3).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "bvhsim/traversal/material_sampling.h"
#include "bvhsim/traversal/random.h"
#include "bvhsim/traversal/ray_cone.h"

namespace bvhsim::traversal {
namespace {

TEST(SpreadAngle, FollowsTheDynamicSchedule) {
    const LodPolicy policy;  // T = 30, theta_delta = 3
    EXPECT_EQ(spread_angle_degrees(policy, 0), 0.0f) << "camera segment: exact";
    EXPECT_EQ(spread_angle_degrees(policy, 1), 3.0f)
        << "H(0) = 1: the small angle opens at the first diffuse vertex";
    EXPECT_EQ(spread_angle_degrees(policy, 2), 30.0f);
    EXPECT_EQ(spread_angle_degrees(policy, 5), 30.0f);
    const LodPolicy narrow{2.0f, 3.0f};
    EXPECT_EQ(spread_angle_degrees(narrow, 2), 3.0f) << "max(T, theta_delta)";
}

TEST(RayCone, ScatterAndPropagate) {
    const LodPolicy policy;
    RayCone cone = camera_cone();
    EXPECT_FALSE(cone.lod_enabled());
    cone = propagate(cone, 10.0f);
    EXPECT_EQ(cone.width, 0.0f) << "the camera cone has no spread";
    cone = scatter(cone, /*diffuse=*/false, policy);
    EXPECT_EQ(cone.tan_theta, 0.0f) << "a specular vertex keeps the angle";
    cone = scatter(cone, true, policy);
    EXPECT_EQ(cone.diffuse_bounces, 1);
    EXPECT_FLOAT_EQ(cone.tan_theta, std::tan(3.0f * static_cast<float>(M_PI) / 180.0f));
    cone = propagate(cone, 2.0f);
    EXPECT_FLOAT_EQ(cone.width, 2.0f * std::tan(3.0f * static_cast<float>(M_PI) / 180.0f));
    const float width = cone.width;
    cone = scatter(cone, false, policy);
    EXPECT_EQ(cone.width, width) << "the radius carries over the vertex";
    cone = scatter(cone, true, policy);
    EXPECT_FLOAT_EQ(cone.tan_theta, std::tan(30.0f * static_cast<float>(M_PI) / 180.0f));
    EXPECT_TRUE(cone.lod_enabled());
    const RayCone off = scatter(scatter(camera_cone(), true, {0.0f, 3.0f}), true, {0.0f, 3.0f});
    EXPECT_FALSE(off.lod_enabled()) << "T = 0 turns the extension off";
}

TEST(RayCone, AoConeAndProxyNormal) {
    EXPECT_FLOAT_EQ(ao_cone(45.0f).tan_theta, 1.0f);
    EXPECT_EQ(ao_cone(0.0f).tan_theta, 0.0f);
    EXPECT_EQ(proxy_face_normal(0, {1, 0, 0}), glm::vec3(-1, 0, 0));
    EXPECT_EQ(proxy_face_normal(1, {0, -2, 0}), glm::vec3(0, 1, 0));
    EXPECT_EQ(proxy_face_normal(2, {0.3f, 0.1f, 0.5f}), glm::vec3(0, 0, -1));
    EXPECT_THROW(check_policy({-1.0f, 3.0f}), std::invalid_argument);
    EXPECT_THROW(check_policy({85.0f, 3.0f}), std::invalid_argument);
    EXPECT_THROW(check_policy({30.0f, NAN}), std::invalid_argument);
    EXPECT_NO_THROW(check_policy({30.0f, 3.0f}));
}

// Pearson's chi-square statistic of observed counts against expected probabilities.
double chi_square(const std::vector<double>& counts, const std::vector<double>& probabilities,
                  double draws) {
    double statistic = 0.0;
    for (size_t i = 0; i < counts.size(); ++i) {
        const double expected = probabilities[i] * draws;
        statistic += (counts[i] - expected) * (counts[i] - expected) / expected;
    }
    return statistic;
}

TEST(MaterialSampling, UniformOverARangeIsUniform) {
    const TriangleRange range{1000, 50};
    std::vector<double> counts(range.count, 0.0);
    const int draws = 200000;
    for (int i = 0; i < draws; ++i) {
        const uint32_t triangle =
            sample_uniform(range, traversal::random_float({7, static_cast<uint32_t>(i), 0, 0}, 0));
        ASSERT_GE(triangle, range.first);
        ASSERT_LT(triangle, range.first + range.count);
        counts[triangle - range.first] += 1.0;
    }
    // 49 degrees of freedom: the 0.999 quantile is 85.35.
    EXPECT_LT(chi_square(counts, std::vector<double>(range.count, 1.0 / range.count), draws),
              85.35);
    EXPECT_EQ(sample_uniform(range, 0.9999999f), range.first + range.count - 1);
}

TEST(MaterialSampling, AreaWeightedFollowsArea) {
    std::vector<float> areas(40);
    for (size_t i = 0; i < areas.size(); ++i)
        areas[i] = 1.0f + static_cast<float>(i % 10);  // 1..10
    areas[5] = 0.0f;                                   // a degenerate triangle is never picked
    const AreaWeightedSampler sampler(areas);
    const TriangleRange range{4, 30};
    const double total = std::accumulate(areas.begin() + range.first,
                                         areas.begin() + range.first + range.count, 0.0);
    std::vector<double> counts(range.count, 0.0), probabilities;
    for (uint32_t k = 0; k < range.count; ++k)
        probabilities.push_back(areas[range.first + k] / total);
    const int draws = 200000;
    for (int i = 0; i < draws; ++i)
        counts[sampler.sample(range,
                              traversal::random_float({8, static_cast<uint32_t>(i), 0, 0}, 0)) -
               range.first] += 1.0;
    EXPECT_EQ(counts[5 - range.first], 0.0);
    counts.erase(counts.begin() + (5 - range.first));
    probabilities.erase(probabilities.begin() + (5 - range.first));
    // 28 degrees of freedom: the 0.999 quantile is 56.89.
    EXPECT_LT(chi_square(counts, probabilities, draws), 56.89);
    EXPECT_EQ(sampler.memory_bytes(), (areas.size() + 1) * sizeof(double));
}

TEST(MaterialSampling, BarycentricsAreUniformOnTheTriangle) {
    // Uniform on the triangle: each of the 4 midpoint sub-triangles gets a quarter.
    std::vector<double> counts(4, 0.0);
    const int draws = 100000;
    for (int i = 0; i < draws; ++i) {
        traversal::RandomKey key{9, static_cast<uint32_t>(i), 0, 0};
        const glm::vec2 b =
            sample_barycentric(traversal::random_float(key, 0), traversal::random_float(key, 1));
        ASSERT_GE(b.x, 0.0f);
        ASSERT_GE(b.y, 0.0f);
        ASSERT_LE(b.x + b.y, 1.0f + 1e-6f);
        const int region = b.x > 0.5f ? 0 : b.y > 0.5f ? 1 : (b.x + b.y < 0.5f ? 2 : 3);
        counts[region] += 1.0;
    }
    EXPECT_LT(chi_square(counts, {0.25, 0.25, 0.25, 0.25}, draws), 16.27);  // 3 dof, 0.999
}

}  // namespace
}  // namespace bvhsim::traversal
