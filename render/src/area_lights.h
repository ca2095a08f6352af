// area_lights.h: the emissive triangles as area lights for next-event estimation. A light
// point is drawn with probability proportional to area over all emissive triangles (pick a
// triangle by its share of the total area, then a uniform point on it), so its density is
// 1 / total_area per unit area everywhere on the lights. Lights emit from both faces.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "bvhsim/bvh/bvh_image.h"
#include "bvhsim/scene/scene.h"

namespace bvhsim::render {

struct LightSample {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 1.0f, 0.0f};  ///< unit geometric normal (either side emits)
    glm::vec3 radiance{0.0f};
    float pdf_area = 0.0f;  ///< 1 / total emissive area
};

class AreaLights {
  public:
    AreaLights(const scene::Scene& scene, const bvh::BvhImage& image);
    bool empty() const { return m_total_area <= 0.0; }
    float pdf_area() const { return empty() ? 0.0f : static_cast<float>(1.0 / m_total_area); }
    size_t count() const { return m_triangles.size(); }
    /// A light point from three uniforms (triangle pick, two for the point).
    LightSample sample(float u_pick, float u1, float u2) const;

  private:
    const scene::Scene& m_scene;
    std::vector<uint32_t> m_triangles;  // original triangle indices
    std::vector<double> m_cumulative;   // running area sums, m_cumulative.back() = total
    double m_total_area = 0.0;
};

}  // namespace bvhsim::render
