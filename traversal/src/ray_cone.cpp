#include "bvhsim/traversal/ray_cone.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace bvhsim::traversal {
namespace {

float heaviside(int x) {
    return x >= 0 ? 1.0f : 0.0f;
}  // H(0) = 1 (docs/traversal.md §2)

float tan_degrees(float degrees) {
    return static_cast<float>(
        std::tan(static_cast<double>(degrees) * 3.14159265358979323846 / 180.0));
}

}  // namespace

float spread_angle_degrees(const LodPolicy& policy, int diffuse_bounces) {
    return std::max(heaviside(diffuse_bounces - 2) * policy.angle_degrees,
                    heaviside(diffuse_bounces - 1) * policy.small_angle_degrees);
}

RayCone camera_cone() {
    return RayCone{};
}

RayCone propagate(const RayCone& cone, float distance) {
    RayCone next = cone;
    if (std::isfinite(distance) && distance > 0.0f)
        next.width = cone.width + distance * cone.tan_theta;
    return next;
}

RayCone scatter(const RayCone& arriving, bool diffuse, const LodPolicy& policy) {
    if (!diffuse)
        return arriving;  // "does not change the angle at a reflection on a specular surface"
    RayCone next = arriving;
    next.diffuse_bounces = arriving.diffuse_bounces + 1;
    next.accept = policy.accept;
    next.tan_theta = policy.angle_degrees > 0.0f
                         ? tan_degrees(spread_angle_degrees(policy, next.diffuse_bounces))
                         : 0.0f;
    if (policy.angle_degrees <= 0.0f) next.width = 0.0f;  // the extension off: exact rays
    return next;
}

RayCone ao_cone(float angle_degrees, float width, const AcceptPolicy& accept) {
    RayCone cone;
    cone.accept = accept;
    cone.tan_theta = angle_degrees > 0.0f ? tan_degrees(angle_degrees) : 0.0f;
    cone.width = width;
    return cone;
}

glm::vec3 proxy_face_normal(unsigned axis, glm::vec3 dir) {
    glm::vec3 normal(0.0f);
    if (axis < 3) normal[axis] = dir[axis] < 0.0f ? 1.0f : -1.0f;
    return normal;
}

void check_policy(const LodPolicy& policy) {
    for (float angle : {policy.angle_degrees, policy.small_angle_degrees}) {
        if (!std::isfinite(angle) || angle < 0.0f || angle > LodPolicy::kMaxAngleDegrees)
            throw std::invalid_argument("LOD angles must lie in [0, 80] degrees, got " +
                                        std::to_string(angle));
    }
}

}  // namespace bvhsim::traversal
