// The LOD policy of the paper (Ikeda, Kulkarni, Harada 2022, §2.2 and §3.2; docs/traversal.md
// §2): a geometric ray cone per path, with the
// paper's convention — theta is the cone's HALF-angle and w its RADIUS at the ray origin.
//
//   theta_r = max(H(b_d - 2) * T, H(b_d - 1) * theta_delta),  H(x) = 1 for x >= 0
//   w_next  = w + t * tan(theta)      (the radius grows along each segment)
//
// b_d counts the diffuse bounces so far: camera rays (b_d = 0) are exact, the first diffuse
// vertex opens the small angle theta_delta (default 3 deg), the second the user angle T
// (default 30 deg). Specular bounces keep the angle. Direct-light shadow rays are exact.
#pragma once

#include <glm/glm.hpp>

#include "bvhsim/traversal/lod_accept_policy.h"

namespace bvhsim::traversal {

struct LodPolicy {
    /// T, the user spread angle in degrees (paper Table 1: 30). 0 disables the extension.
    float angle_degrees = 30.0f;
    /// theta_delta, the small angle after the first diffuse bounce, degrees (paper: 3).
    float small_angle_degrees = 3.0f;
    /// The acceptance policy of every LOD ray (docs/lod_policies.md; default: the paper's).
    AcceptPolicy accept;
    /// Largest accepted T: tan grows without bound towards 90 degrees (docs/decisions.md §3).
    static constexpr float kMaxAngleDegrees = 80.0f;
};

/// The cone a ray carries: the instruction's lod_tan and lod_width operands.
struct RayCone {
    float tan_theta = 0.0f;   ///< lod_tan
    float width = 0.0f;       ///< lod_width, the radius at the ray origin
    int diffuse_bounces = 0;  ///< b_d
    AcceptPolicy accept;      ///< the acceptance policy of approxParams
    bool lod_enabled() const { return tan_theta > 0.0f || width > 0.0f; }
};

/// theta_r in degrees for b_d diffuse bounces (the dynamic spread angle, paper §3.2).
float spread_angle_degrees(const LodPolicy& policy, int diffuse_bounces);

/// The camera's cone: theta = 0, w = 0.
RayCone camera_cone();

/// The cone after travelling `distance` along a segment: w += distance * tan(theta).
RayCone propagate(const RayCone& cone, float distance);

/// The cone of the next segment after a scattering vertex: a diffuse vertex increments b_d
/// and takes the angle of the schedule; a specular vertex keeps the angle.
RayCone scatter(const RayCone& arriving, bool diffuse, const LodPolicy& policy);

/// An ambient-occlusion ray's cone: theta = T from the AO origin, w given (the paper uses 0),
/// under the acceptance policy `accept`.
RayCone ao_cone(float angle_degrees, float width = 0.0f, const AcceptPolicy& accept = {});

/// The shading normal at a proxy hit: the AABB face the ray entered, -sign(dir[axis]) e_axis
/// (docs/instruction.md §14).
glm::vec3 proxy_face_normal(unsigned axis, glm::vec3 dir);

/// Throws std::invalid_argument when an angle is negative, not finite or above 80 degrees.
void check_policy(const LodPolicy& policy);

}  // namespace bvhsim::traversal
