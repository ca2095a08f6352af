#include "area_lights.h"

#include <algorithm>

#include "bvhsim/traversal/material_sampling.h"
#include "shading_point.h"

namespace bvhsim::render {

AreaLights::AreaLights(const scene::Scene& scene, const bvh::BvhImage& image) : m_scene(scene) {
    // BVH order, so the light list (and every draw) is fixed by the node image.
    for (size_t i = 0; i < image.triangle_count(); ++i) {
        if (!image.emissive[i]) continue;
        const uint32_t t = image.triangle_order[i];
        const glm::vec3 a = scene.vertex(t, 0), b = scene.vertex(t, 1), c = scene.vertex(t, 2);
        const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
        if (!(area > 0.0)) continue;
        m_total_area += area;
        m_triangles.push_back(t);
        m_cumulative.push_back(m_total_area);
    }
}

LightSample AreaLights::sample(float u_pick, float u1, float u2) const {
    LightSample s;
    if (empty()) return s;
    const double target = static_cast<double>(u_pick) * m_total_area;
    const auto it = std::upper_bound(m_cumulative.begin(), m_cumulative.end(), target);
    const size_t index = std::min<size_t>(it - m_cumulative.begin(), m_triangles.size() - 1);
    const uint32_t t = m_triangles[index];
    const glm::vec2 bary = traversal::sample_barycentric(u1, u2);
    const glm::vec3 a = m_scene.vertex(t, 0), b = m_scene.vertex(t, 1), c = m_scene.vertex(t, 2);
    s.position = a + bary.x * (b - a) + bary.y * (c - a);
    s.normal = glm::normalize(glm::cross(b - a, c - a));
    const uint32_t material = m_scene.triangle_materials[t];
    s.radiance = emission_at(m_scene, material, triangle_uv(m_scene, t, bary.x, bary.y));
    s.pdf_area = pdf_area();
    return s;
}

}  // namespace bvhsim::render
