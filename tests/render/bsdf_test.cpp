// The BRDF: Lambert and GGX sampling weights agree with f cos / pdf, the sampler's density
// integrates to one, and a white furnace of the BRDF itself never gains energy.
#include <gtest/gtest.h>

#include <cmath>

#include "bvhsim/render/bsdf.h"
#include "bvhsim/traversal/random.h"

namespace bvhsim::render {
namespace {

constexpr float kPi = 3.14159265358979323846f;

glm::vec3 direction(float theta_degrees) {
    const float t = theta_degrees * kPi / 180.0f;
    return {std::sin(t), 0.0f, std::cos(t)};
}

TEST(Bsdf, LambertOnlyWeightIsTheAlbedo) {
    SurfaceMaterial m;
    m.base_color = glm::vec3(0.5f, 0.25f, 1.0f);
    m.specular_layer = false;
    const glm::vec3 n(0, 0, 1);
    for (uint32_t i = 0; i < 64; ++i) {
        const traversal::RandomKey key{7, i, 0, 0};
        const BsdfSample s =
            bsdf_sample(m, n, direction(40), traversal::random_float(key, 0),
                        traversal::random_float(key, 1), traversal::random_float(key, 2));
        ASSERT_TRUE(s.valid);
        EXPECT_NEAR(s.weight.r, 0.5f, 1e-5f);
        EXPECT_NEAR(s.weight.g, 0.25f, 1e-5f);
        EXPECT_NEAR(s.weight.b, 1.0f, 1e-5f);
        EXPECT_NEAR(s.pdf, glm::dot(n, s.wi) / kPi, 1e-5f);
    }
}

// Directional albedo of a white material by the sampler and by uniform hemisphere sampling:
// the two estimators agree (so pdf and eval are consistent) and stay <= 1 (no energy gain).
TEST(Bsdf, SampledAndUniformAlbedoAgree) {
    const glm::vec3 n(0, 0, 1);
    for (float roughness : {0.3f, 0.6f, 1.0f}) {
        for (float metallic : {0.0f, 1.0f}) {
            SurfaceMaterial m;
            m.base_color = glm::vec3(1.0f);
            m.metallic = metallic;
            m.roughness = roughness;
            const glm::vec3 wo = direction(30);
            double sampled = 0.0, uniform = 0.0, pdf_integral = 0.0;
            const int count = 200000;
            for (int i = 0; i < count; ++i) {
                const traversal::RandomKey key{3, static_cast<uint32_t>(i), 0, 0};
                const BsdfSample s =
                    bsdf_sample(m, n, wo, traversal::random_float(key, 0),
                                traversal::random_float(key, 1), traversal::random_float(key, 2));
                if (s.valid) sampled += s.weight.g;
                // Uniform hemisphere direction: pdf 1 / (2 pi).
                const float z = traversal::random_float(key, 3),
                            phi = 2.0f * kPi * traversal::random_float(key, 4);
                const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
                const glm::vec3 wi(r * std::cos(phi), r * std::sin(phi), z);
                uniform += bsdf_eval(m, n, wo, wi).g * z * 2.0f * kPi;
                pdf_integral += bsdf_pdf(m, n, wo, wi) * 2.0f * kPi;
            }
            sampled /= count;
            uniform /= count;
            pdf_integral /= count;
            SCOPED_TRACE("roughness " + std::to_string(roughness) + " metallic " +
                         std::to_string(metallic));
            EXPECT_NEAR(sampled, uniform, 0.02);
            EXPECT_LE(sampled, 1.0 + 1e-3);
            // Single-scattering GGX loses energy as roughness grows (Kulla & Conty 2017):
            // about two thirds of it for a white metal at roughness 1.
            EXPECT_GT(sampled, roughness < 0.5f ? 0.85 : 0.25);
            // Reflected half vectors below the surface are the only deficit of the density.
            EXPECT_LE(pdf_integral, 1.02);
            EXPECT_GT(pdf_integral, roughness < 0.5f ? 0.9 : 0.45);
        }
    }
}

TEST(Bsdf, BelowTheSurfaceIsBlack) {
    SurfaceMaterial m;
    const glm::vec3 n(0, 0, 1);
    EXPECT_EQ(bsdf_eval(m, n, direction(30), -direction(30)), glm::vec3(0.0f));
    EXPECT_EQ(bsdf_pdf(m, n, direction(30), -direction(30)), 0.0f);
    EXPECT_FALSE(bsdf_sample(m, n, -direction(10), 0.5f, 0.5f, 0.5f).valid);
}

}  // namespace
}  // namespace bvhsim::render
