#include "shading_point.h"

#include <cmath>

#include "bvhsim/traversal/material_sampling.h"

namespace bvhsim::render {
namespace {

glm::vec3 ray_dir(const BvhTraversalRay& ray) {
    return {ray.dir[0], ray.dir[1], ray.dir[2]};
}
glm::vec3 ray_origin(const BvhTraversalRay& ray) {
    return {ray.origin[0], ray.origin[1], ray.origin[2]};
}

// The shading normal of a triangle point: interpolated vertex normals when all three are
// given, else the geometric normal; flipped onto the geometric normal's side.
glm::vec3 interpolated_normal(const scene::Scene& scene, uint32_t triangle, float u, float v,
                              glm::vec3 geometric) {
    const scene::TriangleIndices& t = scene.triangles[triangle];
    const glm::vec3 na = scene.normals[t.a], nb = scene.normals[t.b], nc = scene.normals[t.c];
    if (na == glm::vec3(0.0f) || nb == glm::vec3(0.0f) || nc == glm::vec3(0.0f)) return geometric;
    glm::vec3 n = (1.0f - u - v) * na + u * nb + v * nc;
    const float length = glm::length(n);
    if (!(length > 0.0f) || !std::isfinite(length)) return geometric;
    n /= length;
    return glm::dot(n, geometric) < 0.0f ? -n : n;
}

}  // namespace

glm::vec2 triangle_uv(const scene::Scene& scene, uint32_t triangle, float u, float v) {
    const scene::TriangleIndices& t = scene.triangles[triangle];
    return (1.0f - u - v) * scene.uvs[t.a] + u * scene.uvs[t.b] + v * scene.uvs[t.c];
}

SurfaceMaterial material_at(const scene::Scene& scene, uint32_t material_index, glm::vec2 uv,
                            bool specular_layer) {
    const scene::Material& m = scene.materials[material_index];
    glm::vec4 base = m.base_color_factor;
    if (m.base_color_texture >= 0) base *= scene.textures[m.base_color_texture].sample(uv);
    SurfaceMaterial out;
    out.base_color = glm::vec3(base);
    out.metallic = glm::clamp(m.metallic, 0.0f, 1.0f);
    out.roughness = glm::clamp(m.roughness, 0.0f, 1.0f);
    out.specular_layer = specular_layer;
    return out;
}

glm::vec3 emission_at(const scene::Scene& scene, uint32_t material_index, glm::vec2 uv) {
    const scene::Material& m = scene.materials[material_index];
    if (!m.is_emissive()) return glm::vec3(0.0f);
    glm::vec3 e = m.emissive_factor;
    if (m.emissive_texture >= 0) e *= glm::vec3(scene.textures[m.emissive_texture].sample(uv));
    return e;
}

ShadingPoint shade_hit(const RenderContext& context, const RenderSettings& settings,
                       const BvhTraversalRay& ray, const BvhTraversalHit& hit,
                       const ProxyUniforms& proxy_uniforms) {
    const scene::Scene& scene = *context.scene;
    const bvh::BvhImage& image = *context.image;
    ShadingPoint p;
    const glm::vec3 dir = ray_dir(ray);
    float u = hit.u, v = hit.v;
    glm::vec3 normal;
    if (hit.kind == BVH_HIT_TRIANGLE) {
        p.triangle = hit.primitive;
        const uint32_t t = image.triangle_order[p.triangle];
        const glm::vec3 a = scene.vertex(t, 0), b = scene.vertex(t, 1), c = scene.vertex(t, 2);
        p.position = a + u * (b - a) + v * (c - a);
        normal = glm::cross(b - a, c - a);
    } else if (hit.kind == BVH_HIT_PROXY) {
        // EXT(lod): stochastic material sampling (paper §2.2; docs/traversal.md §2-3).
        p.proxy = true;
        const traversal::TriangleRange range =
            traversal::proxy_range(image.words, hit.node, image.range_table_offset);
        p.triangle = settings.area_weighted && context.area_sampler
                         ? context.area_sampler->sample(range, proxy_uniforms.pick)
                         : traversal::sample_uniform(range, proxy_uniforms.pick);
        const glm::vec2 bary =
            traversal::sample_barycentric(proxy_uniforms.bary_u, proxy_uniforms.bary_v);
        u = bary.x;
        v = bary.y;
        p.position = ray_origin(ray) + hit.t * dir;
        normal = traversal::proxy_face_normal(hit.face, dir);
    } else {
        return p;
    }
    const float length = glm::length(normal);
    if (!(length > 0.0f) || !std::isfinite(length)) return p;
    p.geometric_normal = normal / length;
    if (glm::dot(p.geometric_normal, dir) > 0.0f) p.geometric_normal = -p.geometric_normal;
    const uint32_t original = image.triangle_order[p.triangle];
    const uint32_t material = scene.triangle_materials[original];
    p.uv = triangle_uv(scene, original, u, v);
    p.shading_normal = p.proxy ? p.geometric_normal
                               : interpolated_normal(scene, original, u, v, p.geometric_normal);
    p.material = material_at(scene, material, p.uv, settings.specular_layer);
    if (!p.proxy) p.emission = emission_at(scene, material, p.uv);
    p.valid = true;
    return p;
}

}  // namespace bvhsim::render
