// tile_timing.h: a render's timing under the density rule (isa_model/timing/README.md, "Ray
// density"). The render's own frame makes the images, untimed; the timing model times a tile
// frame instead: the bands of the 1920x1080-density frame of the same camera (density_tiles.h),
// traced by the same renderer (so bounce and shadow rays are those a real frame spawns), its
// warm-up rows warming the caches, on the GPU share of its bands. Renders that differ only in
// their seed share one tile frame (RenderContext::tile_cache).
#pragma once

#include "bvhsim/render/renderers.h"
#include "bvhsim/traversal/density_tiles.h"

namespace bvhsim::render {

/// The renderers' frames over a density plan's local pixels (nullptr: the settings' frame).
RenderResult render_ao_frame(const RenderContext& context, const RenderSettings& settings,
                             const ProgressFn& progress, const traversal::DensityPlan* tiles);
RenderResult render_pt_frame(const RenderContext& context, const RenderSettings& settings,
                             const ProgressFn& progress, const traversal::DensityPlan* tiles);

/// The render, timed as the context's density asks: its own frame timed (kRun, no timing, or
/// a run of at least 1920 x 1080 pixels), or its own frame untimed and the tile frame's timing
/// (cycles per ray type and bounce, the frame report, the sensitivity cycles) in its place.
RenderResult render_timed_at_density(const RenderContext& context, const RenderSettings& settings,
                                     const ProgressFn& progress);

}  // namespace bvhsim::render
