// Scenes, node images and ray batches shared by the benchmarks, built once per process.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "bvh_traverse.h"
#include "bvhsim/bvh/build_bvh.h"
#include "bvhsim/scene/scene.h"

namespace bvhsim::bench {

struct BenchScene {
    scene::Scene scene;
    bvh::BvhBuild build;
    float size = 1.0f;
    std::vector<BvhTraversalRay> camera;  ///< 480x270 primary rays
    std::vector<BvhTraversalRay> ao;      ///< AO rays from the camera hits, exact (T = 0)
};

/// "loft" (default) or "city" (large); built on first use.
const BenchScene& bench_scene(const std::string& name);

/// The AO rays with the cone of half-angle `degrees`.
std::vector<BvhTraversalRay> with_angle(const std::vector<BvhTraversalRay>& rays, float degrees);

}  // namespace bvhsim::bench
