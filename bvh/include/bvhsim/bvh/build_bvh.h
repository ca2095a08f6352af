// build_bvh.h: scene -> node memory image in one call, timed (what `bvhsim bvh`, the
// renderers and the benchmarks use).
#pragma once

#include "bvhsim/bvh/binned_sah_builder.h"
#include "bvhsim/bvh/bvh_image.h"
#include "bvhsim/scene/scene.h"

namespace bvhsim::bvh {

struct BvhBuild {
    BvhImage image;
    double build_seconds = 0.0;     ///< triangle boxes + binary build + encoding
    double binary_seconds = 0.0;    ///< the binned SAH build alone
    double encode_seconds = 0.0;    ///< collapse + encoding alone
    double coverage_seconds = 0.0;  ///< the coverage table, when asked for (not in build_seconds)
};

/// Per-triangle boxes (original order), exact fp32 min/max of the vertices.
std::vector<Aabb> triangle_boxes(const scene::Scene& scene);

/// Builds the BVH of a scene (validated scenes only: see scene::check_scene).
BvhBuild build_bvh(const scene::Scene& scene, const BuildConfig& config = {});

}  // namespace bvhsim::bvh
