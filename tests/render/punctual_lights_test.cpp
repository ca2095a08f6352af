// Next-event estimation to KHR_lights_punctual lights against closed forms, with direct light
// only (max_bounces 0, no environment) on a Lambertian plane of albedo a, seen through a
// camera so narrow (0.5 degree) that each image shows one point p of the plane:
//   point light of I candela at distance d:  L = a / pi * I cos(theta) / d^2,
//   spot light: the same times the extension's smooth cone falloff (1 inside the inner angle,
//   0 outside the outer one), a directional light of E lux: L = a / pi * E cos(theta), and 0
//   in the shadow of an occluder.
// Tolerances: the image's mean over p's 0.5 degree footprint differs from L(p) by the
// curvature of L over it (< 1e-3 relative here); stated per test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include <glm/gtc/constants.hpp>

#include "render_test_scenes.h"

namespace bvhsim::render {
namespace {

using test::add_quad;
using test::build;
using test::render_on;

constexpr float kAlbedo = 0.5f;

// A 20 x 20 Lambertian floor at y = 0 and nothing else.
scene::Scene floor_scene() {
    scene::Scene s;
    s.name = "lit floor";
    scene::Material m;
    m.base_color_factor = glm::vec4(glm::vec3(kAlbedo), 1.0f);
    m.metallic = 0.0f;
    s.materials.push_back(m);
    add_quad(s, {-10.0f, 0.0f, -10.0f}, {0.0f, 0.0f, 20.0f}, {20.0f, 0.0f, 0.0f}, 0);
    return s;
}

// Looks straight down at floor point (x, 0, z) from height 3.
void aim_at(scene::Scene& s, float x, float z, float fov_degrees = 0.5f) {
    s.camera.position = glm::vec3(x, 3.0f, z);
    s.camera.look_direction = glm::vec3(0.0f, -1.0f, 0.0f);
    s.camera.up = glm::vec3(0.0f, 0.0f, -1.0f);
    s.camera.vertical_fov_degrees = fov_degrees;
    s.camera.aspect = 1.0f;
}

RenderSettings direct_only(int size = 8, int spp = 4) {
    RenderSettings s;
    s.mode = RenderMode::kPt;
    s.width = s.height = size;
    s.spp = spp;
    s.max_bounces = 0;
    s.specular_layer = false;
    s.policy.angle_degrees = 0.0f;
    s.environment.kind = EnvironmentKind::kNone;
    return s;
}

double mean_green(const Image& image) {
    double sum = 0.0;
    for (const auto& p : image.pixels) sum += p.g;
    return sum / static_cast<double>(image.size());
}

scene::PunctualLight light_at(scene::LightType type, glm::vec3 position, float intensity) {
    scene::PunctualLight l;
    l.type = type;
    l.position = position;
    l.direction = glm::vec3(0.0f, -1.0f, 0.0f);
    l.intensity = intensity;
    return l;
}

// The plane's radiance at (x, 0, 0) under `light`.
double render_floor_at(const scene::PunctualLight& light, float x, int spp = 4) {
    scene::Scene s = floor_scene();
    s.lights = {light};
    aim_at(s, x, 0.0f);
    const auto t = build(std::move(s));
    return mean_green(render_on(*t, "cpu", direct_only(8, spp)).image);
}

TEST(PunctualLights, PointLightFallsOffAsCosOverDistanceSquared) {
    const float intensity = 20.0f;
    for (const float h : {1.0f, 2.0f}) {
        for (const float x : {0.0f, 1.0f, 2.5f}) {
            const double d = std::hypot(x, h), cos_theta = h / d;
            const double expected = kAlbedo / glm::pi<double>() * intensity * cos_theta / (d * d);
            const double got =
                render_floor_at(light_at(scene::LightType::kPoint, {0.0f, h, 0.0f}, intensity), x);
            EXPECT_NEAR(got, expected, 2e-3 * expected) << "h " << h << " x " << x;
        }
    }
}

TEST(PunctualLights, RangeWindowsThePointLight) {
    // Range 4 at distance 2: the extension's window 1 - (d / range)^4 = 15 / 16; beyond: 0.
    scene::PunctualLight light = light_at(scene::LightType::kPoint, {0.0f, 2.0f, 0.0f}, 20.0f);
    light.range = 4.0f;
    const double full = kAlbedo / glm::pi<double>() * 20.0 / 4.0;
    EXPECT_NEAR(render_floor_at(light, 0.0f), full * 15.0 / 16.0, 2e-3 * full);
    light.range = 1.9f;
    EXPECT_EQ(render_floor_at(light, 0.0f), 0.0);
}

// KHR_lights_punctual README "Inner and Outer Cone Angles", written out independently here.
double cone_falloff(double theta, double inner, double outer) {
    const double scale = 1.0 / std::max(0.001, std::cos(inner) - std::cos(outer));
    const double t = std::clamp(std::cos(theta) * scale - std::cos(outer) * scale, 0.0, 1.0);
    return t * t;
}

TEST(PunctualLights, SpotConeIsFullInsideZeroOutsideAndSmoothBetween) {
    const float h = 2.0f, intensity = 30.0f;
    const double inner = glm::radians(20.0), outer = glm::radians(40.0);
    scene::PunctualLight spot = light_at(scene::LightType::kSpot, {0.0f, h, 0.0f}, intensity);
    spot.inner_cone_radians = static_cast<float>(inner);
    spot.outer_cone_radians = static_cast<float>(outer);
    for (const double degrees : {0.0, 10.0, 25.0, 30.0, 35.0, 45.0, 60.0}) {
        const double theta = glm::radians(degrees);
        const auto x = static_cast<float>(h * std::tan(theta));
        const double d = std::hypot(x, h);
        const double point = kAlbedo / glm::pi<double>() * intensity * std::cos(theta) / (d * d);
        const double falloff = cone_falloff(theta, inner, outer);
        if (degrees <= 20.0) {
            EXPECT_EQ(falloff, 1.0);
        }
        if (degrees >= 40.0) {
            EXPECT_EQ(falloff, 0.0);
        }
        const double got = render_floor_at(spot, x);
        // Between the cones the falloff's slope over the footprint adds up to 1e-2 relative.
        EXPECT_NEAR(got, point * falloff, 1e-2 * point) << degrees << " degrees";
        if (falloff == 0.0) {
            EXPECT_EQ(got, 0.0) << degrees << " degrees";
        }
    }
}

TEST(PunctualLights, DirectionalLightCastsTheOccludersShadow) {
    // A 0.5 x 0.5 occluder at y = 1 under a sun shining straight down; the camera sits at
    // y = 0.5 between them and looks down with a 90 degree field: the middle of the picture is
    // in the shadow (black), its corners see the lit floor, a / pi * E.
    const float lux = 3.0f;
    for (const bool occluded : {true, false}) {
        scene::Scene s = floor_scene();
        if (occluded)
            add_quad(s, {-0.25f, 1.0f, -0.25f}, {0.0f, 0.0f, 0.5f}, {0.5f, 0.0f, 0.0f}, 0);
        s.lights = {light_at(scene::LightType::kDirectional, glm::vec3(0.0f), lux)};
        aim_at(s, 0.0f, 0.0f, 90.0f);
        s.camera.position.y = 0.5f;
        const auto t = build(std::move(s));
        const Image image = render_on(*t, "cpu", direct_only(16, 2)).image;
        const double lit = kAlbedo / glm::pi<double>() * lux;
        auto at = [&](int x, int y) { return static_cast<double>(image.pixels[y * 16 + x].g); };
        EXPECT_NEAR(at(0, 0), lit, 1e-5 * lit);
        EXPECT_NEAR(at(15, 15), lit, 1e-5 * lit);
        for (const int c : {7, 8}) EXPECT_EQ(at(c, c), occluded ? 0.0 : at(0, 0)) << occluded;
    }
}

TEST(PunctualLights, OneLightDrawnPerVertexIsUnbiased) {
    // Two point lights: each sample draws one and weighs it by 2, so the image's mean is the
    // sum of the two single-light images within 4 standard errors of the draw (one draw per
    // pixel sample: 8 x 8 pixels x 16 spp).
    const auto a = light_at(scene::LightType::kPoint, {0.0f, 1.0f, 0.0f}, 10.0f);
    const auto b = light_at(scene::LightType::kPoint, {1.0f, 2.0f, 0.5f}, 40.0f);
    scene::Scene s = floor_scene();
    s.lights = {a, b};
    aim_at(s, 0.2f, 0.0f);
    const auto t = build(std::move(s));
    const double both = mean_green(render_on(*t, "cpu", direct_only(8, 16)).image);
    scene::Scene sa = floor_scene(), sb = floor_scene();
    sa.lights = {a};
    sb.lights = {b};
    aim_at(sa, 0.2f, 0.0f);
    aim_at(sb, 0.2f, 0.0f);
    const double la = mean_green(render_on(*build(std::move(sa)), "cpu", direct_only(8, 16)).image);
    const double lb = mean_green(render_on(*build(std::move(sb)), "cpu", direct_only(8, 16)).image);
    const double standard_error = std::fabs(la - lb) / std::sqrt(8.0 * 8.0 * 16.0);
    EXPECT_NEAR(both, la + lb, 4.0 * standard_error + 1e-6 * (la + lb));
}

TEST(PunctualLights, ShadowRaysAreCountedAsShadowRays) {
    scene::Scene s = floor_scene();
    s.lights = {light_at(scene::LightType::kPoint, {0.0f, 1.0f, 0.0f}, 1.0f)};
    aim_at(s, 0.0f, 0.0f);
    const auto t = build(std::move(s));
    const RenderResult r = render_on(*t, "cpu", direct_only(8, 2));
    const auto json = r.cost.to_json();
    EXPECT_EQ(json["by_ray_type"]["shadow"]["rays"], 8u * 8u * 2u);  // one per camera hit
}

// The torus scene with a point and a spot light added and a dim sky, rendered with LOD.
std::unique_ptr<test::TestScene> lit_torus() {
    scene::Scene s = scene::find_builtin_scene("torus")->generate();
    const scene::Bounds bounds = scene::scene_bounds(s);
    const glm::vec3 top(bounds.center().x, bounds.max.y, bounds.center().z);
    s.lights = {light_at(scene::LightType::kPoint, top * 0.5f + bounds.center() * 0.5f, 5.0f),
                light_at(scene::LightType::kSpot, top, 50.0f)};
    return build(std::move(s));
}

RenderSettings lod_settings(ShadowCone cone) {
    RenderSettings s;
    s.mode = RenderMode::kPt;
    s.width = 48;
    s.height = 27;
    s.spp = 2;
    s.max_bounces = 3;
    s.policy.angle_degrees = 30.0f;
    s.shadow_cone = cone;
    s.environment = parse_environment("uniform:0.2,0.2,0.25");
    return s;
}

bool same_bits(const Image& a, const Image& b) {
    return a.pixels.size() == b.pixels.size() &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.size() * sizeof(glm::vec3)) == 0;
}

TEST(PunctualLights, SameBitsOnAnyThreadCountAndBothBackends) {
    const auto t = lit_torus();
    const RenderSettings s = lod_settings(ShadowCone::kDeeper);
    const RenderResult many = render_on(*t, "cpu", s, 0);
    const RenderResult one = render_on(*t, "cpu", s, 1);
    EXPECT_TRUE(same_bits(many.image, one.image));
    EXPECT_EQ(many.cost.to_json()["by_ray_type"]["shadow"]["box_fetches"],
              one.cost.to_json()["by_ray_type"]["shadow"]["box_fetches"]);
    std::string why;
    if (!traversal::opencl_available(&why)) GTEST_SKIP() << "no OpenCL platform: " << why;
    const RenderResult cl = render_on(*t, "opencl", s);
    EXPECT_TRUE(same_bits(many.image, cl.image));
    for (const char* key : {"rays", "box_fetches", "tri_fetches", "proxies"})
        EXPECT_EQ(many.cost.to_json()["by_ray_type"]["shadow"][key],
                  cl.cost.to_json()["by_ray_type"]["shadow"][key])
            << key;
}

TEST(PunctualLights, ShadowRaysFollowTheShadowCone) {
    // Exact shadow rays never accept a proxy; with the deeper cone, shadow rays from the second
    // vertex on are LOD rays, towards the punctual lights as towards the area light.
    const auto t = lit_torus();
    const auto exact = render_on(*t, "cpu", lod_settings(ShadowCone::kExact)).cost.to_json();
    const auto deeper = render_on(*t, "cpu", lod_settings(ShadowCone::kDeeper)).cost.to_json();
    EXPECT_EQ(exact["by_ray_type"]["shadow"]["proxies"], 0u);
    EXPECT_GT(deeper["by_ray_type"]["shadow"]["proxies"].get<uint64_t>(), 0u);
    EXPECT_EQ(deeper["by_ray_type"]["shadow"]["by_bounce"]["0"]["proxies"], 0u);
}

}  // namespace
}  // namespace bvhsim::render
