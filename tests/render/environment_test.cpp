// The environment light: --environment parsing, the lat-long image's orientation, "auto" per
// scene, and the white furnace: a Lambertian sphere of albedo a under a uniform sky of
// radiance 1 renders a. On a convex object every bounce ray escapes and each path's weight is
// the albedo exactly (cosine sampling of a Lambertian BRDF), so the estimator has no variance
// at all: the bound is float rounding (1e-5 relative) for any sample count.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/gtc/constants.hpp>

#include "bvhsim/render/image.h"
#include "bvhsim/render/metrics.h"
#include "render_test_scenes.h"

namespace bvhsim::render {
namespace {

using test::build;
using test::render_on;

// A UV sphere of radius 1 at the origin, flat-shaded (zero vertex normals: geometric normals).
scene::Scene sphere_scene(float albedo, int rings = 24, int segments = 48) {
    scene::Scene s;
    s.name = "furnace sphere";
    scene::Material m;
    m.base_color_factor = glm::vec4(glm::vec3(albedo), 1.0f);
    m.metallic = 0.0f;
    s.materials.push_back(m);
    auto vertex = [&](int ring, int segment) {
        const float theta = glm::pi<float>() * static_cast<float>(ring) / rings;
        const float phi = glm::two_pi<float>() * static_cast<float>(segment) / segments;
        s.positions.push_back(glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                                        std::sin(theta) * std::sin(phi)));
        s.normals.push_back(glm::vec3(0.0f));
        s.uvs.push_back(glm::vec2(0.0f));
        return static_cast<uint32_t>(s.positions.size() - 1);
    };
    for (int r = 0; r < rings; ++r)
        for (int g = 0; g < segments; ++g) {
            const int next = (g + 1) % segments;  // the seam shares its vertices: no crack
            const uint32_t a = vertex(r, g), b = vertex(r + 1, g), c = vertex(r + 1, next),
                           d = vertex(r, next);
            if (r > 0) s.triangles.push_back({a, b, d});
            if (r + 1 < rings) s.triangles.push_back({b, c, d});
        }
    s.triangle_materials.assign(s.triangles.size(), 0);
    s.camera.position = glm::vec3(0.0f, 0.0f, 4.0f);
    s.camera.look_direction = glm::vec3(0.0f, 0.0f, -1.0f);
    s.camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
    s.camera.vertical_fov_degrees = 40.0f;
    s.camera.aspect = 1.0f;
    return s;
}

RenderSettings furnace_settings() {
    RenderSettings s;
    s.mode = RenderMode::kPt;
    s.width = s.height = 32;
    s.spp = 4;
    s.max_bounces = 4;
    s.specular_layer = false;
    s.policy.angle_degrees = 0.0f;
    s.environment = parse_environment("uniform:1,1,1");
    return s;
}

TEST(Environment, WhiteFurnaceSphereRendersItsAlbedo) {
    for (const float albedo : {0.3f, 0.8f}) {
        const auto t = build(sphere_scene(albedo));
        const Image image = render_on(*t, "cpu", furnace_settings()).image;
        // The central 8 x 8 pixels see only the sphere, the corners only the sky.
        for (int y = 12; y < 20; ++y)
            for (int x = 12; x < 20; ++x)
                EXPECT_NEAR(image.pixels[y * 32 + x].g, albedo, 1e-5f * albedo) << x << "," << y;
        EXPECT_EQ(image.pixels[0].g, 1.0f);
        EXPECT_EQ(image.pixels[32 * 32 - 1].r, 1.0f);
    }
}

TEST(Environment, UniformRadianceScalesTheImage) {
    const auto t = build(sphere_scene(0.5f));
    RenderSettings s = furnace_settings();
    s.environment = parse_environment("uniform:2,0.5,0");
    const Image image = render_on(*t, "cpu", s).image;
    const glm::vec3 centre = image.pixels[16 * 32 + 16];
    EXPECT_NEAR(centre.r, 1.0f, 1e-5f);
    EXPECT_NEAR(centre.g, 0.25f, 1e-5f);
    EXPECT_EQ(centre.b, 0.0f);
}

TEST(Environment, NoneAndAutoOnALitSceneLeaveEscapedRaysBlack) {
    const auto lit = build(test::closed_box(0.5f, glm::vec3(1.0f)));
    EXPECT_EQ(resolve_environment({}, scene::has_light(lit->scene)).kind, EnvironmentKind::kNone);
    const auto dark = build(sphere_scene(0.5f));
    const Environment sky = resolve_environment({}, scene::has_light(dark->scene));
    EXPECT_EQ(sky.kind, EnvironmentKind::kUniform);
    EXPECT_TRUE(sky.default_sky);
    EXPECT_EQ(sky.radiance, kDefaultSkyRadiance);
    RenderSettings s = furnace_settings();
    s.environment = parse_environment("none");
    const Image image = render_on(*dark, "cpu", s).image;
    for (const auto& p : image.pixels) EXPECT_EQ(p, glm::vec3(0.0f));
    EXPECT_THROW(require_lit(image, "exact"), BlackImageError);
    s.environment = Environment{};  // auto: the default sky on an unlit scene
    EXPECT_NO_THROW(require_lit(render_on(*dark, "cpu", s).image, "exact"));
}

TEST(Environment, BadSpecificationsAreRejectedWithOneLine) {
    for (const char* bad : {"uniform:1,1", "uniform:1,1,1,1", "uniform:-1,0,0", "uniform:a,b,c",
                            "uniform:inf,0,0", "sky.png", "missing.hdr", "nothing"}) {
        try {
            parse_environment(bad);
            ADD_FAILURE() << bad << " accepted";
        } catch (const std::invalid_argument& error) {
            const std::string message = error.what();
            EXPECT_EQ(message.find('\n'), std::string::npos) << message;
            EXPECT_EQ(message.rfind("--environment: ", 0), 0u) << message;
        }
    }
}

TEST(Environment, LatLongImageLooksUpByDirection) {
    // Texel (x, y) holds (x, y, 1): +Y reads the top row, -Y the bottom one, -Z the centre
    // column, +X three quarters across (u = 0.5 + atan2(x, -z) / 2 pi).
    const std::filesystem::path dir =
        std::filesystem::path(BVHSIM_BINARY_DIR) / "test_scratch" / "environment";
    std::filesystem::create_directories(dir);
    Image texels(16, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x) texels.pixels[y * 16 + x] = glm::vec3(x, y, 1);
    const std::string file = (dir / "gradient.exr").string();
    write_exr(texels, file);
    const Environment e = parse_environment(file);
    ASSERT_EQ(e.kind, EnvironmentKind::kImage);
    EXPECT_EQ(environment_radiance(e, {0.0f, 1.0f, 0.0f}).y, 0.0f);
    EXPECT_EQ(environment_radiance(e, {0.0f, -1.0f, 0.0f}).y, 7.0f);
    EXPECT_EQ(environment_radiance(e, {0.0f, 0.0f, -1.0f}), glm::vec3(8.0f, 4.0f, 1.0f));
    EXPECT_EQ(environment_radiance(e, {1.0f, 0.0f, 0.0f}).x, 12.0f);
    EXPECT_EQ(environment_radiance(e, {-1.0f, 0.0f, 0.0f}).x, 4.0f);
    EXPECT_EQ(e.image->fingerprint.size(), 16u);
}

TEST(Environment, RadianceHdrFileReads) {
    // A 4 x 2 Radiance RGBE file (flat scanlines: narrower than 8 pixels), every texel (2, 1,
    // 0.5): RGBE mantissas 128, 64, 32 with exponent byte 130 (2^(130 - 128) / 256 x m).
    const std::filesystem::path dir =
        std::filesystem::path(BVHSIM_BINARY_DIR) / "test_scratch" / "environment";
    std::filesystem::create_directories(dir);
    const std::string file = (dir / "flat.hdr").string();
    std::string bytes = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 4\n";
    for (int i = 0; i < 8; ++i) bytes += std::string({'\x80', '\x40', '\x20', '\x82'});
    std::ofstream(file, std::ios::binary) << bytes;
    const Environment e = parse_environment(file);
    ASSERT_EQ(e.kind, EnvironmentKind::kImage);
    EXPECT_EQ(e.image->width, 4);
    EXPECT_EQ(e.image->height, 2);
    const glm::vec3 r = environment_radiance(e, {0.0f, 0.0f, -1.0f});
    EXPECT_NEAR(r.x, 2.0f, 0.02f);  // a reader may add half a mantissa step
    EXPECT_NEAR(r.y, 1.0f, 0.02f);
    EXPECT_NEAR(r.z, 0.5f, 0.02f);
}

}  // namespace
}  // namespace bvhsim::render
