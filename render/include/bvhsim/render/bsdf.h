// bsdf.h: the glTF 2.0 metallic-roughness BRDF (glTF spec Appendix B) the path tracer shades
// with: a Lambert diffuse lobe plus a GGX microfacet specular lobe,
//
//   f = (1 - metallic) (1 - F) base / pi  +  F D G / (4 |n.l| |n.v|)
//   F = F0 + (1 - F0) (1 - v.h)^5   (Schlick 1994),  F0 = mix(0.04, base, metallic)
//   D = GGX / Trowbridge-Reitz with alpha = roughness^2 (Walter et al. 2007 eq. 33;
//       Karis 2013 for the squared-roughness remapping)
//   G = G1(l) G1(v), the separable Smith term for GGX (Walter et al. 2007 eq. 34)
//
// Sampling picks a lobe with a probability from its approximate albedo, then a direction by
// the lobe's own density (cosine hemisphere; GGX half vectors by D(h) |n.h|, Walter eq. 35-36),
// and returns the one-sample mixture density of both lobes so MIS weights stay consistent.
#pragma once

#include <glm/glm.hpp>

namespace bvhsim::render {

/// A surface's BRDF inputs at one point (textures already applied).
struct SurfaceMaterial {
    glm::vec3 base_color{0.8f};
    float metallic = 0.0f;
    float roughness = 1.0f;
    bool specular_layer = true;  ///< false: pure Lambert with base_color (tests, furnace)
};

/// GGX alpha from perceptual roughness, clamped away from a delta lobe (alpha >= 1e-3).
float ggx_alpha(float roughness);

/// f(wo, wi) for unit vectors on the side of `n` (wo towards the viewer). 0 below the surface.
glm::vec3 bsdf_eval(const SurfaceMaterial& material, glm::vec3 n, glm::vec3 wo, glm::vec3 wi);

/// The sampling density of wi (solid angle) that bsdf_sample uses.
float bsdf_pdf(const SurfaceMaterial& material, glm::vec3 n, glm::vec3 wo, glm::vec3 wi);

struct BsdfSample {
    glm::vec3 wi{0.0f};
    glm::vec3 weight{0.0f};  ///< f |n.wi| / pdf
    float pdf = 0.0f;
    bool specular_lobe = false;  ///< the GGX lobe was chosen
    bool valid = false;
};

/// Samples wi from three uniforms (lobe choice, then two for the direction).
BsdfSample bsdf_sample(const SurfaceMaterial& material, glm::vec3 n, glm::vec3 wo, float u_lobe,
                       float u1, float u2);

}  // namespace bvhsim::render
