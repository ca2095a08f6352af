// shading_point.h: what a shader knows at a traversal hit. A triangle hit interpolates the
// triangle's UVs and vertex normals; a proxy hit (docs/traversal.md §2-3, paper §2.2) reads the
// proxy's triangle range (one counted 128 B fetch), picks a triangle with the ray's random number,
// uses its material at a random barycentric point for the UVs, and shades with the normal
// of the box face the ray entered.
#pragma once

#include <glm/glm.hpp>

#include "bvh_traverse.h"
#include "bvhsim/render/bsdf.h"
#include "bvhsim/render/render_settings.h"

namespace bvhsim::render {

struct ShadingPoint {
    bool valid = false;
    bool proxy = false;
    glm::vec3 position{0.0f};
    glm::vec3 geometric_normal{0.0f, 0.0f, 1.0f};  ///< unit, facing the incoming ray
    glm::vec3 shading_normal{0.0f, 0.0f, 1.0f};    ///< unit, same side as geometric_normal
    glm::vec2 uv{0.0f};
    uint32_t triangle = 0;  ///< BVH order: the hit triangle or the one picked at a proxy
    SurfaceMaterial material;
    glm::vec3 emission{0.0f};  ///< emitted radiance (both faces), triangle hits only
};

/// The uniforms a proxy hit consumes: the triangle pick and the barycentric point.
struct ProxyUniforms {
    float pick = 0.0f, bary_u = 0.0f, bary_v = 0.0f;
};

/// Builds the shading point of `hit` for `ray` (hit.kind != NONE).
ShadingPoint shade_hit(const RenderContext& context, const RenderSettings& settings,
                       const BvhTraversalRay& ray, const BvhTraversalHit& hit,
                       const ProxyUniforms& proxy_uniforms);

/// glTF base colour (factor x texture) and emission (factor x texture) at a triangle point.
SurfaceMaterial material_at(const scene::Scene& scene, uint32_t material_index, glm::vec2 uv,
                            bool specular_layer);
glm::vec3 emission_at(const scene::Scene& scene, uint32_t material_index, glm::vec2 uv);

/// Interpolated UV of an original-order triangle at barycentrics (u, v) of vertices b, c.
glm::vec2 triangle_uv(const scene::Scene& scene, uint32_t triangle, float u, float v);

}  // namespace bvhsim::render
