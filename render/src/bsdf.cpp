#include "bvhsim/render/bsdf.h"

#include <algorithm>
#include <cmath>

#include "bvhsim/render/metrics.h"
#include "bvhsim/traversal/ray_batches.h"

namespace bvhsim::render {
namespace {

constexpr float kPi = 3.14159265358979323846f;

glm::vec3 fresnel_f0(const SurfaceMaterial& m) {
    return glm::mix(glm::vec3(0.04f), m.base_color, m.metallic);
}

glm::vec3 schlick(glm::vec3 f0, float cos_theta) {
    const float x = 1.0f - std::clamp(cos_theta, 0.0f, 1.0f);
    const float x5 = x * x * x * x * x;
    return f0 + (glm::vec3(1.0f) - f0) * x5;
}

float ggx_d(float n_dot_h, float alpha) {
    const float a2 = alpha * alpha;
    const float d = n_dot_h * n_dot_h * (a2 - 1.0f) + 1.0f;
    return a2 / (kPi * d * d);
}

float smith_g1(float n_dot_x, float alpha) {
    const float a2 = alpha * alpha;
    return 2.0f * n_dot_x / (n_dot_x + std::sqrt(a2 + (1.0f - a2) * n_dot_x * n_dot_x));
}

// Probability of choosing the GGX lobe: its Fresnel weight at normal view against the
// diffuse lobe's albedo, kept in [0.1, 0.9] so neither lobe starves (all GGX for metals).
float specular_probability(const SurfaceMaterial& m, float n_dot_v) {
    if (!m.specular_layer) return 0.0f;
    const float spec = luminance(schlick(fresnel_f0(m), n_dot_v));
    const float diffuse = (1.0f - m.metallic) * luminance(m.base_color) * (1.0f - spec);
    if (!(diffuse > 0.0f)) return 1.0f;
    return std::clamp(spec / (spec + diffuse), 0.1f, 0.9f);
}

float ggx_pdf(glm::vec3 n, glm::vec3 wo, glm::vec3 wi, float alpha) {
    const glm::vec3 h = glm::normalize(wo + wi);
    const float n_dot_h = glm::dot(n, h), v_dot_h = glm::dot(wo, h);
    if (!(n_dot_h > 0.0f) || !(v_dot_h > 0.0f)) return 0.0f;
    return ggx_d(n_dot_h, alpha) * n_dot_h / (4.0f * v_dot_h);
}

}  // namespace

float ggx_alpha(float roughness) {
    const float r = std::clamp(roughness, 0.0f, 1.0f);
    return std::max(r * r, 1e-3f);
}

glm::vec3 bsdf_eval(const SurfaceMaterial& m, glm::vec3 n, glm::vec3 wo, glm::vec3 wi) {
    const float n_dot_l = glm::dot(n, wi), n_dot_v = glm::dot(n, wo);
    if (!(n_dot_l > 0.0f) || !(n_dot_v > 0.0f)) return glm::vec3(0.0f);
    if (!m.specular_layer) return m.base_color / kPi;
    const glm::vec3 h = glm::normalize(wo + wi);
    const float alpha = ggx_alpha(m.roughness);
    const glm::vec3 f = schlick(fresnel_f0(m), glm::dot(wo, h));
    const float d = ggx_d(std::max(0.0f, glm::dot(n, h)), alpha);
    const float g = smith_g1(n_dot_l, alpha) * smith_g1(n_dot_v, alpha);
    const glm::vec3 specular = f * (d * g / (4.0f * n_dot_l * n_dot_v));
    const glm::vec3 diffuse = (1.0f - m.metallic) * (glm::vec3(1.0f) - f) * m.base_color / kPi;
    return diffuse + specular;
}

float bsdf_pdf(const SurfaceMaterial& m, glm::vec3 n, glm::vec3 wo, glm::vec3 wi) {
    const float n_dot_l = glm::dot(n, wi), n_dot_v = glm::dot(n, wo);
    if (!(n_dot_l > 0.0f) || !(n_dot_v > 0.0f)) return 0.0f;
    const float p_spec = specular_probability(m, n_dot_v);
    const float diffuse_pdf = n_dot_l / kPi;
    const float spec_pdf = p_spec > 0.0f ? ggx_pdf(n, wo, wi, ggx_alpha(m.roughness)) : 0.0f;
    return p_spec * spec_pdf + (1.0f - p_spec) * diffuse_pdf;
}

BsdfSample bsdf_sample(const SurfaceMaterial& m, glm::vec3 n, glm::vec3 wo, float u_lobe, float u1,
                       float u2) {
    BsdfSample s;
    const float n_dot_v = glm::dot(n, wo);
    if (!(n_dot_v > 0.0f)) return s;
    const float p_spec = specular_probability(m, n_dot_v);
    s.specular_lobe = u_lobe < p_spec;
    if (s.specular_lobe) {
        const float alpha = ggx_alpha(m.roughness);
        const float a2 = alpha * alpha;
        const float cos_h = std::sqrt(std::max(0.0f, (1.0f - u1) / (1.0f + (a2 - 1.0f) * u1)));
        const float sin_h = std::sqrt(std::max(0.0f, 1.0f - cos_h * cos_h));
        const float phi = 2.0f * kPi * u2;
        glm::vec3 t, b;
        traversal::orthonormal_basis(n, t, b);
        const glm::vec3 h = sin_h * std::cos(phi) * t + sin_h * std::sin(phi) * b + cos_h * n;
        s.wi = glm::reflect(-wo, h);
    } else {
        s.wi = traversal::cosine_hemisphere(n, u1, u2);
    }
    s.pdf = bsdf_pdf(m, n, wo, s.wi);
    const float n_dot_l = glm::dot(n, s.wi);
    if (!(s.pdf > 0.0f) || !(n_dot_l > 0.0f) || !std::isfinite(s.pdf)) return s;
    s.weight = bsdf_eval(m, n, wo, s.wi) * (n_dot_l / s.pdf);
    s.valid = std::isfinite(s.weight.x + s.weight.y + s.weight.z);
    return s;
}

}  // namespace bvhsim::render
