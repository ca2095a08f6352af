// punctual_lights.h: the scene's KHR_lights_punctual lights for next-event estimation. A
// punctual light is a delta light (a point, or a direction): no BSDF sample can hit it, so it
// is reached by next-event estimation alone and needs no MIS. Each shading point draws ONE
// light, uniformly, with its own random number (selection probability 1 / count, divided
// out), so a vertex sends at most one shadow ray towards them however many there are, and
// the estimate stays unbiased.
#pragma once

#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "bvhsim/scene/scene.h"

namespace bvhsim::render {

/// What a drawn light delivers at a point: the unit direction towards it, how far it is
/// (infinity for a directional light) and the irradiance it gives a surface facing it,
/// already divided by the selection probability (multiply by the BSDF and the cosine).
struct PunctualSample {
    bool valid = false;
    glm::vec3 direction{0.0f};
    float distance = INFINITY;
    glm::vec3 irradiance{0.0f};
};

/// KHR_lights_punctual README "Range Property": the recommended smooth window
/// max(min(1 - (d / range)^4, 1), 0), applied on top of the inverse square law; 1 for an
/// infinite range (range = 0).
float range_window(float distance, float range);

/// KHR_lights_punctual README "Inner and Outer Cone Angles": the spot's angular attenuation at
/// cos_angle = dot(spot direction, direction from the light to the point): scale =
/// 1 / max(0.001, cos(inner) - cos(outer)), offset = -cos(outer) scale,
/// attenuation = clamp(cos_angle scale + offset, 0, 1)^2.
float spot_attenuation(float cos_angle, float inner_cone_radians, float outer_cone_radians);

/// The irradiance light `light` gives at `point` on a surface facing it (before the cosine):
/// point and spot: colour x intensity x window / d^2 (x the cone); directional: colour x
/// intensity. `direction` and `distance` are set to where the light is.
glm::vec3 light_irradiance(const scene::PunctualLight& light, glm::vec3 point, glm::vec3& direction,
                           float& distance);

class PunctualLights {
  public:
    explicit PunctualLights(const scene::Scene& scene) : m_lights(scene.lights) {}
    bool empty() const { return m_lights.empty(); }
    std::size_t count() const { return m_lights.size(); }
    /// Draws one light uniformly with `u_pick` and evaluates it at `point`.
    PunctualSample sample(glm::vec3 point, float u_pick) const;

  private:
    const std::vector<scene::PunctualLight>& m_lights;
};

}  // namespace bvhsim::render
