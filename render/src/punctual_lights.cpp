#include "punctual_lights.h"

#include <algorithm>

namespace bvhsim::render {

float range_window(float distance, float range) {
    if (!(range > 0.0f)) return 1.0f;
    const float ratio = distance / range;
    const float ratio2 = ratio * ratio;
    return std::clamp(1.0f - ratio2 * ratio2, 0.0f, 1.0f);
}

float spot_attenuation(float cos_angle, float inner_cone_radians, float outer_cone_radians) {
    const float cos_outer = std::cos(outer_cone_radians);
    const float scale = 1.0f / std::max(0.001f, std::cos(inner_cone_radians) - cos_outer);
    const float offset = -cos_outer * scale;
    const float attenuation = std::clamp(cos_angle * scale + offset, 0.0f, 1.0f);
    return attenuation * attenuation;
}

glm::vec3 light_irradiance(const scene::PunctualLight& light, glm::vec3 point, glm::vec3& direction,
                           float& distance) {
    const glm::vec3 emitted = light.color * light.intensity;
    if (light.type == scene::LightType::kDirectional) {
        // README "Directional": light travels along the node's -Z, in lux.
        direction = -light.direction;
        distance = INFINITY;
        return emitted;
    }
    const glm::vec3 to_light = light.position - point;
    distance = glm::length(to_light);
    if (!(distance > 0.0f) || !std::isfinite(distance)) return glm::vec3(0.0f);
    direction = to_light / distance;
    // Candela to irradiance: I / d^2 (README "Point" and "Spot"), windowed by the range.
    float scale = range_window(distance, light.range) / (distance * distance);
    if (light.type == scene::LightType::kSpot)
        scale *= spot_attenuation(glm::dot(light.direction, -direction), light.inner_cone_radians,
                                  light.outer_cone_radians);
    return emitted * scale;
}

PunctualSample PunctualLights::sample(glm::vec3 point, float u_pick) const {
    PunctualSample s;
    if (m_lights.empty()) return s;
    const std::size_t count = m_lights.size();
    const std::size_t index =
        std::min(static_cast<std::size_t>(u_pick * static_cast<float>(count)), count - 1);
    const glm::vec3 irradiance = light_irradiance(m_lights[index], point, s.direction, s.distance);
    if (irradiance == glm::vec3(0.0f)) return s;
    s.irradiance = irradiance * static_cast<float>(count);  // / (1 / count)
    s.valid = true;
    return s;
}

}  // namespace bvhsim::render
