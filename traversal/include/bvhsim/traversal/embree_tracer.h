// Embree 3 on the same triangles: the independent exact-hit oracle of the tests and the speed
// anchor of the benchmarks (docs/architecture.md §5, §6). Closest hits with rtcIntersect1,
// occlusion with rtcOccluded1, one ray at a time as a shader would.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "bvh_traverse.h"
#include "bvhsim/scene/scene.h"

namespace bvhsim::traversal {

struct EmbreeHit {
    float t = INFINITY;       ///< +inf: no hit
    uint32_t triangle = ~0u;  ///< original (Scene) triangle index
    float u = 0.0f, v = 0.0f;
};

class EmbreeTracer {
  public:
    /// Builds an Embree scene of `scene`'s triangles (RTC_BUILD_QUALITY_HIGH, robust mode).
    explicit EmbreeTracer(const scene::Scene& scene);
    ~EmbreeTracer();
    EmbreeTracer(const EmbreeTracer&) = delete;
    EmbreeTracer& operator=(const EmbreeTracer&) = delete;

    /// Hits in (0, ray.extent), as bvhsim's traversal accepts them.
    EmbreeHit intersect(const BvhTraversalRay& ray) const;
    bool occluded(const BvhTraversalRay& ray) const;

    /// Every ray with `threads` threads (0 = all cores); any-hit rays use rtcOccluded1 and
    /// report t = 0 for "occluded".
    void trace(std::span<const BvhTraversalRay> rays, std::span<EmbreeHit> hits,
               unsigned threads = 0) const;

  private:
    struct Handles;
    std::unique_ptr<Handles> m_handles;
};

}  // namespace bvhsim::traversal
