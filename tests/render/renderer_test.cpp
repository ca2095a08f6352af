// The renderers: deterministic bits (twice, any thread count, both backends), LOD at T = 0
// equal to the exact render, closed-form AO, and a path-traced white furnace.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "bvhsim/render/render_report.h"
#include "render_test_scenes.h"

namespace bvhsim::render {
namespace {

using test::build;
using test::builtin;
using test::render_on;

RenderSettings small(RenderMode mode, float angle) {
    RenderSettings s;
    s.mode = mode;
    s.width = 48;
    s.height = 27;
    s.spp = 2;
    s.ao_rays = 2;
    s.ao_length = 0.5f;
    s.max_bounces = 3;
    s.policy.angle_degrees = angle;
    return s;
}

bool same_bits(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.size() * sizeof(glm::vec3)) == 0;
}

// Every counter of every ray type and bounce (not the wall times).
void expect_same_counters(const RenderResult& a, const RenderResult& b) {
    auto strip = [](nlohmann::ordered_json j) {
        j.erase("traversal_seconds");
        for (auto& [type, entry] : j["by_ray_type"].items()) {
            entry.erase("traversal_seconds");
            for (auto& [bounce, cost] : entry["by_bounce"].items()) cost.erase("traversal_seconds");
        }
        return j;
    };
    EXPECT_EQ(strip(a.cost.to_json()), strip(b.cost.to_json()));
    EXPECT_EQ(a.pixels.box_fetches, b.pixels.box_fetches);
    EXPECT_EQ(a.pixels.tri_fetches, b.pixels.tri_fetches);
}

class RendererModes : public ::testing::TestWithParam<RenderMode> {};

TEST_P(RendererModes, SameBitsTwiceAndAnyThreadCount) {
    const auto& scene = builtin("cornell");
    const RenderSettings s = small(GetParam(), 30.0f);
    const RenderResult a = render_on(scene, "cpu", s, 0);
    const RenderResult b = render_on(scene, "cpu", s, 0);
    const RenderResult c = render_on(scene, "cpu", s, 1);
    EXPECT_TRUE(same_bits(a.image, b.image));
    EXPECT_TRUE(same_bits(a.image, c.image));
    expect_same_counters(a, b);
    expect_same_counters(a, c);
    EXPECT_GT(a.cost.total().proxies, 0u) << "T = 30 should accept some proxies";
}

TEST_P(RendererModes, CpuAndOpenclBackendsAgree) {
    std::string why;
    if (!traversal::opencl_available(&why)) GTEST_SKIP() << "no OpenCL platform: " << why;
    const auto& scene = builtin("cornell");
    const RenderSettings s = small(GetParam(), 30.0f);
    const RenderResult cpu = render_on(scene, "cpu", s);
    const RenderResult cl = render_on(scene, "opencl", s);
    EXPECT_TRUE(same_bits(cpu.image, cl.image));
    expect_same_counters(cpu, cl);
}

TEST_P(RendererModes, AngleZeroEqualsExactBitForBit) {
    const auto& scene = builtin("torus");
    RenderSettings lod = small(GetParam(), 0.0f);
    lod.policy.small_angle_degrees = 3.0f;  // T = 0 switches the whole extension off
    RenderSettings exact = exact_settings(lod);
    exact.policy.small_angle_degrees = 0.0f;
    const RenderResult a = render_on(scene, "cpu", lod);
    const RenderResult b = render_on(scene, "cpu", exact);
    EXPECT_TRUE(same_bits(a.image, b.image));
    expect_same_counters(a, b);
    EXPECT_EQ(a.cost.total().proxies, 0u);
    EXPECT_EQ(a.cost.total().range_fetches, 0u);
    // The LOD render at T = 30 differs and fetches less.
    const RenderResult wide = render_on(scene, "cpu", small(GetParam(), 30.0f));
    EXPECT_LT(wide.cost.total().box_fetches + wide.cost.total().tri_fetches,
              a.cost.total().box_fetches + a.cost.total().tri_fetches);
}

INSTANTIATE_TEST_SUITE_P(AoAndPt, RendererModes,
                         ::testing::Values(RenderMode::kAo, RenderMode::kPt),
                         [](const auto& info) { return std::string(mode_name(info.param)); });

TEST(AoRenderer, OpenFloorIsUnoccluded) {
    const auto floor = build(test::open_floor());
    for (float angle : {0.0f, 30.0f, 60.0f}) {
        RenderSettings s = small(RenderMode::kAo, angle);
        s.ao_length = 5.0f;
        const RenderResult r = render_on(*floor, "cpu", s);
        for (const auto& p : r.image.pixels) ASSERT_EQ(p, glm::vec3(1.0f)) << "angle " << angle;
    }
}

TEST(AoRenderer, InsideAClosedBoxIsFullyOccluded) {
    const auto box = build(test::closed_box(0.5f, glm::vec3(0.0f)));
    for (float angle : {0.0f, 30.0f}) {
        RenderSettings s = small(RenderMode::kAo, angle);
        s.ao_length = 10.0f;  // longer than the box's diagonal
        const RenderResult r = render_on(*box, "cpu", s);
        for (const auto& p : r.image.pixels) ASSERT_EQ(p, glm::vec3(0.0f)) << "angle " << angle;
    }
}

// A closed box whose walls all emit E and reflect albedo a (Lambert): every path vertex sees
// radiance E plus a times what arrives, so with NEE at vertices 0..M (M = max_bounces) the
// expected pixel value is E (1 + a + ... + a^(M+1)). Checked within 4 standard errors.
TEST(PathTracer, WhiteFurnaceConvergesToTheClosedForm) {
    const float albedo = 0.5f, emission = 1.0f;
    const auto box = build(test::closed_box(albedo, glm::vec3(emission)));
    RenderSettings s = small(RenderMode::kPt, 0.0f);
    s.spp = 8;
    s.max_bounces = 6;
    s.rr_start_bounce = 2;
    s.specular_layer = false;
    const RenderResult r = render_on(*box, "cpu", s);
    double expected = 0.0;
    for (int k = 0; k <= s.max_bounces + 1; ++k) expected += emission * std::pow(albedo, k);
    double sum = 0.0, sum2 = 0.0;
    for (const auto& p : r.image.pixels) {
        sum += p.g;
        sum2 += static_cast<double>(p.g) * p.g;
    }
    const double n = static_cast<double>(r.image.size());
    const double mean = sum / n, stderr_mean = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
    EXPECT_NEAR(mean, expected, 4.0 * stderr_mean + 1e-4) << "standard error " << stderr_mean;
    EXPECT_LT(stderr_mean, 0.02);
}

TEST(PathTracer, CountsRangeFetchesAtProxies) {
    const RenderResult r = render_on(builtin("cornell"), "cpu", small(RenderMode::kPt, 45.0f));
    const RayCost total = r.cost.total();
    EXPECT_GT(total.range_fetches, 0u);
    EXPECT_LE(total.range_fetches, total.proxies);
    // Shadow and camera rays are exact: no proxies there.
    const auto json = r.cost.to_json();
    EXPECT_EQ(json["by_ray_type"]["camera"]["proxies"], 0u);
    EXPECT_EQ(json["by_ray_type"]["shadow"]["proxies"], 0u);
}

}  // namespace
}  // namespace bvhsim::render
