// embree_reference.h: Embree 3 on the same triangles, as the speed and quality anchor
// (docs/architecture.md §6): its own scene build (rtcNewScene + a triangle geometry +
// rtcCommitScene) and, for a comparable SAH cost, rtcBuildBVH as a 4-wide, one-triangle-per-
// leaf reference builder whose tree is priced with the same formula as bvh_statistics.h.
#pragma once

#include <cstdint>

#include "bvhsim/bvh/bvh_statistics.h"
#include "bvhsim/scene/scene.h"

namespace bvhsim::bvh {

struct EmbreeOptions {
    int threads = 0;                ///< 0 = Embree's default (every hardware thread)
    bool scene_build = true;        ///< time rtcNewScene .. rtcCommitScene
    bool reference_builder = true;  ///< run rtcBuildBVH and price its tree
};

struct EmbreeReport {
    double scene_build_seconds = 0.0;   ///< geometry set-up (vertex/index copies) + commit
    double scene_commit_seconds = 0.0;  ///< rtcCommitScene alone
    double builder_seconds = 0.0;       ///< rtcBuildBVH (RTC_BUILD_QUALITY_MEDIUM, width 4)
    double builder_sah_cost = 0.0;
    std::uint64_t builder_inner_nodes = 0;
    std::uint64_t builder_leaves = 0;
};

/// Throws std::runtime_error when Embree reports an error.
EmbreeReport run_embree_reference(const scene::Scene& scene, const EmbreeOptions& options = {},
                                  const SahConstants& sah = {});

}  // namespace bvhsim::bvh
