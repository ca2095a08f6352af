// Ray batches the traversal is driven with: camera rays, and ambient-occlusion rays from the
// camera rays' hits (the paper's AO experiments, its Fig. 6-8). Shared by `bvhsim traverse`,
// the renderers and the tests.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "bvh_traverse.h"
#include "bvhsim/bvh/bvh_image.h"
#include "bvhsim/scene/scene.h"
#include "bvhsim/traversal/random.h"
#include "bvhsim/traversal/ray_cone.h"

namespace bvhsim::traversal {

/// The one constructor of a traversal query, for every renderer and workload: the cone's
/// lod_tan and lod_width operands, and BVH_RAY_LOD exactly when the cone is wide (a zero
/// cone issues the exact instruction, paper §3.2).
BvhTraversalRay make_ray(glm::vec3 origin, glm::vec3 dir, float extent,
                         const traversal::RayCone& cone, uint32_t flags);

/// `ray` carrying `cone` instead of its own (its LOD flag and acceptance policy follow the
/// cone; a zero cone carries the paper's, i.e. none).
void set_cone(BvhTraversalRay& ray, const traversal::RayCone& cone);

/// One ray per pixel (row-major, y down), through a jittered point of the pixel when
/// `jitter`; the camera's cone has theta = 0 and w = 0 (paper §3.2: camera rays are exact).
/// Pixels first_pixel .. first_pixel + count - 1 only (as many as the image has), the same rays
/// as in the whole batch.
std::vector<BvhTraversalRay> camera_rays(const scene::Camera& camera, int width, int height,
                                         const RandomKey& key, bool jitter = true,
                                         size_t first_pixel = 0, size_t count = SIZE_MAX);

/// Where a traversal hit lies, and how it faces: position and geometric (or proxy face)
/// normal, oriented against the incoming ray.
struct SurfacePoint {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    bool valid = false;
};
SurfacePoint surface_point(const scene::Scene& scene, const bvh::BvhImage& image,
                           const BvhTraversalRay& ray, const BvhTraversalHit& hit);

/// An orthonormal basis (t, b) around the unit vector n (Duff et al., "Building an
/// Orthonormal Basis, Revisited", JCGT 6(1), 2017).
void orthonormal_basis(glm::vec3 n, glm::vec3& t, glm::vec3& b);

/// The unit direction of a cosine-weighted sample around `normal` from two uniforms.
glm::vec3 cosine_hemisphere(glm::vec3 normal, float u1, float u2);

/// Settings of an AO ray batch.
struct AoSettings {
    int rays_per_hit = 1;
    float length = 1.0f;             ///< AO ray length (the ray's extent)
    float angle_degrees = 0.0f;      ///< the LOD cone half-angle T; 0 = the exact instruction
    float width = 0.0f;              ///< cone radius at the AO origin (the paper uses 0)
    float offset = 1e-4f;            ///< origin offset along the normal, relative to scene size
    traversal::AcceptPolicy accept;  ///< the LOD acceptance policy (docs/lod_policies.md)
};

/// The r-th AO ray (any-hit) of a surface point, as both the AO renderer and the AO workloads
/// make it: a cosine-weighted direction from dimensions 2 + 2r and 3 + 2r of `key` (the
/// point's pixel, sample and bounce), from the point lifted by `offset` along its normal.
BvhTraversalRay ao_ray(const SurfacePoint& point, const RandomKey& key, int r, float offset,
                       float length, const traversal::RayCone& cone);

/// AO rays (any-hit) from each valid surface point (ao_ray 0 under the key with the point's
/// pixel and the ray's index as its sample); `origins_of`
/// gets, per ray, the index of the point it starts from. points[i] is pixel first_pixel + i of the
/// batch (its rays' random key), so a batch generated in consecutive pieces gives the same rays as
/// in one call.
std::vector<BvhTraversalRay> ao_rays(std::span<const SurfacePoint> points,
                                     const AoSettings& settings, float scene_size,
                                     const RandomKey& key,
                                     std::vector<uint32_t>* origins_of = nullptr,
                                     uint32_t first_pixel = 0);

}  // namespace bvhsim::traversal
