// renderers.h: the two renderers , both wavefront loops on the host: generate a ray
// batch, trace it on the context's backend, shade it, emit the next batch.
//
// Exact and LOD renders differ only in settings.policy.angle_degrees: T = 0 gives every ray
// lod_tan = lod_width = 0 and no BVH_RAY_LOD flag, i.e. the baseline instruction, so "exact"
// is the same code path at T = 0 and is bit-identical to a LOD render at T = 0. Random numbers
// are pure functions of (seed, pixel, sample, bounce, dimension) (bvhsim/traversal/random.h), so
// both renders draw the same numbers for the same path vertex (docs/traversal.md §2-3).
#pragma once

#include <functional>
#include <optional>

#include "bvhsim/render/heatmap.h"
#include "bvhsim/render/image.h"
#include "bvhsim/render/ray_stats.h"
#include "bvhsim/render/render_settings.h"
#include "bvhsim/timing/timing_report.h"

namespace bvhsim::render {

struct RenderResult {
    Image image;                  ///< linear radiance (AO: the unoccluded fraction, grey)
    PixelCounters pixels;         ///< fetches per pixel, every ray type
    RenderCost cost;              ///< per ray type and bounce
    double render_seconds = 0.0;  ///< wall time of the whole render (shading included)
    /// The timing model's frame (every pass one dispatch, in frame order); with timing on.
    std::optional<timing::TimingReport> timing;
    /// The frame's total cycles under each of the context's sensitivity variants, in order.
    std::vector<uint64_t> sensitivity_cycles;
    /// With timing: the rays timed (traversal::density_json: the rule, its frame and bands).
    nlohmann::ordered_json density;
};

/// Called as the sample passes of the first pass finish, with (passes done, passes in all).
using ProgressFn = std::function<void(int, int)>;

/// Ambient occlusion: exact camera rays; per camera hit, ao_rays cosine-weighted any-hit rays
/// of length ao_length with the cone theta = T, w = ao_width from the AO origin (docs/traversal.md
/// §2-3). A proxy hit occludes like a triangle. Camera misses are unoccluded (1).
RenderResult render_ao(const RenderContext& context, const RenderSettings& settings,
                       const ProgressFn& progress = {});

/// The path tracer: see path_tracer.cpp for the estimator.
RenderResult render_pt(const RenderContext& context, const RenderSettings& settings,
                       const ProgressFn& progress = {});

/// render_ao or render_pt by settings.mode (settings checked first).
RenderResult render(const RenderContext& context, const RenderSettings& settings,
                    const ProgressFn& progress = {});

}  // namespace bvhsim::render
