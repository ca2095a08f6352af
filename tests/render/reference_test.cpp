// Errors against a converged reference: mean bias, intervals, the reference cache's integrity
// checks, the exact renderer's convergence, AO bias sign and the deeper shadow cone.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "bvhsim/render/metrics.h"
#include "bvhsim/render/reference_cache.h"
#include "bvhsim/render/reference_report.h"
#include "render_test_scenes.h"

namespace bvhsim::render {
namespace {

namespace fs = std::filesystem;
using test::builtin;
using test::render_on;

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(BVHSIM_BINARY_DIR) / "test_tmp" / "reference" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

Image ramp(int w, int h) {
    Image image(w, h);
    for (size_t i = 0; i < image.size(); ++i)
        image.pixels[i] = glm::vec3(0.1f * static_cast<float>(i % 7), 0.5f, 2.0f);
    return image;
}

RenderSettings ao_settings(float angle, int spp, uint32_t seed, float length = 0.5f) {
    RenderSettings s;
    s.mode = RenderMode::kAo;
    s.width = 64;
    s.height = 36;
    s.spp = spp;
    s.seed = seed;
    s.ao_rays = 2;
    s.ao_length = length;
    s.policy.angle_degrees = angle;
    return s;
}

TEST(ReferenceErrors, AnImageAgainstItselfHasNoErrorAndNoBias) {
    const Image a = ramp(5, 3);
    EXPECT_EQ(mean_bias(a, a), 0.0);
    const ErrorMetrics m = compare_images(a, a);
    EXPECT_EQ(m.rmse, 0.0);
    EXPECT_EQ(m.relmse, 0.0);
    EXPECT_EQ(mean_bias(Image(2, 2), Image(2, 2)), 0.0);  // black against black
}

TEST(ReferenceErrors, MeanBiasIsTheSignedRatioOfMeanLuminance) {
    const Image ref(4, 4, glm::vec3(0.5f));
    EXPECT_NEAR(mean_bias(ref, Image(4, 4, glm::vec3(0.55f))), 0.1, 1e-6);
    EXPECT_NEAR(mean_bias(ref, Image(4, 4, glm::vec3(0.4f))), -0.2, 1e-6);
    // Rec. 709 weights: pure green carries 0.7152 of a white pixel's luminance.
    EXPECT_NEAR(mean_bias(Image(1, 1, glm::vec3(1.0f)), Image(1, 1, glm::vec3(0, 1, 0))),
                0.7152 - 1.0, 1e-6);
    EXPECT_THROW(mean_bias(Image(2, 2), Image(2, 3)), std::invalid_argument);
}

TEST(ReferenceErrors, Ci95IsTheStudentTHalfWidth) {
    // {1, 2, 3}: sd 1, t(0.975, 2 dof) = 4.303.
    EXPECT_NEAR(ci95_half_width({1.0, 2.0, 3.0}), 4.303 / std::sqrt(3.0), 1e-9);
    EXPECT_EQ(ci95_half_width({2.0}), 0.0);
    EXPECT_EQ(ci95_half_width({2.0, 2.0, 2.0, 2.0}), 0.0);
}

TEST(ReferenceCache, RoundTripsBitForBitAndWritesAtomically) {
    const fs::path dir = scratch("roundtrip");
    const Image image = ramp(7, 5);
    const std::string key = reference_key("{\"a\":1}");
    EXPECT_EQ(key.size(), 32u);
    EXPECT_NE(key, reference_key("{\"a\":2}"));
    const fs::path file = reference_file(dir, key);
    EXPECT_FALSE(load_reference(file, 7, 5).has_value()) << "nothing cached yet";
    store_reference(file, image, "{\"a\":1}");
    const auto back = load_reference(file, 7, 5);
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(std::memcmp(back->pixels.data(), image.pixels.data(), image.size() * 12), 0);
    EXPECT_FALSE(load_reference(file, 5, 7).has_value()) << "another size is not this image";
    for (const auto& entry : fs::directory_iterator(dir))
        EXPECT_EQ(entry.path().string().find(".partial"), std::string::npos) << entry.path();
}

TEST(ReferenceCache, TruncatedOrCorruptFilesAreNeverUsed) {
    const fs::path dir = scratch("corrupt");
    const Image image = ramp(8, 4);
    const fs::path file = reference_file(dir, reference_key("x"));
    store_reference(file, image, "x");
    const auto size = fs::file_size(file);
    std::string bytes(size, '\0');
    std::ifstream(file, std::ios::binary).read(bytes.data(), static_cast<std::streamsize>(size));
    auto write = [&](const std::string& data) {
        std::ofstream(file, std::ios::binary | std::ios::trunc) << data;
    };
    for (size_t keep : {size_t(0), size_t(20), size - 1}) {
        write(bytes.substr(0, keep));
        EXPECT_FALSE(load_reference(file, 8, 4).has_value()) << "truncated to " << keep;
    }
    write(bytes + "tail");
    EXPECT_FALSE(load_reference(file, 8, 4).has_value()) << "longer than its header says";
    for (size_t at : {size_t(2), size_t(40), size - 3}) {  // magic, a pixel, the last pixel
        std::string flipped = bytes;
        flipped[at] = static_cast<char>(flipped[at] ^ 0x10);
        write(flipped);
        EXPECT_FALSE(load_reference(file, 8, 4).has_value()) << "byte " << at << " flipped";
    }
    write(bytes);
    EXPECT_TRUE(load_reference(file, 8, 4).has_value());
}

// Monte Carlo error variance falls as 1/spp: 4x the samples give about a quarter of the
// relMSE against a reference of 1024 spp (whose own variance adds about 1/256 of the 4-spp
// error). Fixed seeds, so the ratio is one deterministic number; the tolerance [3, 5.3] is
// about three standard deviations of the ratio for 64 x 36 pixels.
TEST(ReferenceErrors, ExactRelMseFallsAboutFourfoldWithFourfoldSamples) {
    const auto& scene = builtin("cornell");
    constexpr float kLength = 2.0f;  // long enough that most pixels are partly occluded (noisy)
    const Image reference = render_on(scene, "cpu", ao_settings(0.0f, 1024, 77, kLength)).image;
    const ErrorMetrics m4 =
        compare_images(reference, render_on(scene, "cpu", ao_settings(0.0f, 4, 1, kLength)).image);
    const ErrorMetrics m16 =
        compare_images(reference, render_on(scene, "cpu", ao_settings(0.0f, 16, 1, kLength)).image);
    const double e4 = m4.relmse, e16 = m16.relmse;
    // The plain MSE (rmse^2) falls by the same factor.
    EXPECT_NEAR((m4.rmse * m4.rmse) / (m16.rmse * m16.rmse), 4.0, 1.0);
    ASSERT_GT(e16, 0.0);
    RecordProperty("relmse_ratio", std::to_string(e4 / e16));
    EXPECT_GT(e4 / e16, 3.0) << "relmse 4 spp " << e4 << ", 16 spp " << e16;
    EXPECT_LT(e4 / e16, 5.3) << "relmse 4 spp " << e4 << ", 16 spp " << e16;
}

// A proxy only adds occlusion (it is accepted no farther than the triangles it stands for), so
// under the same random numbers every LOD AO pixel is at most the exact one and the LOD image's
// mean bias against the exact image is never positive.
TEST(ReferenceErrors, AoLodMeanBiasIsNeverPositive) {
    for (const char* name : {"cornell", "torus", "leaves"}) {
        const auto& scene = builtin(name);
        const Image exact = render_on(scene, "cpu", ao_settings(0.0f, 2, 5)).image;
        for (float angle : {10.0f, 30.0f, 60.0f}) {
            const Image lod = render_on(scene, "cpu", ao_settings(angle, 2, 5)).image;
            EXPECT_LE(mean_bias(exact, lod), 0.0) << name << " T = " << angle;
            if (angle == 60.0f)
                RecordProperty(std::string(name) + "_bias_60",
                               std::to_string(mean_bias(exact, lod)));
            for (size_t i = 0; i < lod.size(); ++i)
                ASSERT_LE(lod.pixels[i].g, exact.pixels[i].g) << name << " pixel " << i;
        }
    }
}

TEST(ShadowCone, DeeperGivesShadowRaysTheirPathsConeExactKeepsThemExact) {
    RenderSettings s;
    s.mode = RenderMode::kPt;
    s.width = 48;
    s.height = 27;
    s.spp = 2;
    s.max_bounces = 3;
    s.policy.angle_degrees = 45.0f;
    const auto& scene = builtin("cornell");
    const auto exact_shadows = render_on(scene, "cpu", s).cost.to_json();
    EXPECT_EQ(exact_shadows["by_ray_type"]["shadow"]["proxies"], 0u);
    s.shadow_cone = ShadowCone::kDeeper;
    const auto deeper = render_on(scene, "cpu", s).cost.to_json();
    EXPECT_GT(deeper["by_ray_type"]["shadow"]["proxies"].get<uint64_t>(), 0u);
    // The first vertex's shadow rays stay exact.
    EXPECT_EQ(deeper["by_ray_type"]["shadow"]["by_bounce"]["0"]["proxies"], 0u);
    // At T = 0 the option changes nothing.
    s.policy.angle_degrees = 0.0f;
    const Image a = render_on(scene, "cpu", s).image;
    s.shadow_cone = ShadowCone::kExact;
    const Image b = render_on(scene, "cpu", s).image;
    EXPECT_EQ(std::memcmp(a.pixels.data(), b.pixels.data(), a.size() * 12), 0);
}

}  // namespace
}  // namespace bvhsim::render
