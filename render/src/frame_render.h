// frame_render.h: what both renderers do around their passes: the result with its per-pixel
// counters, the tracer that fills them, the frame's timing at the end and the wall clock.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>

#include "bvhsim/render/ray_tracer.h"
#include "bvhsim/render/renderers.h"
#include "bvhsim/traversal/density_tiles.h"

namespace bvhsim::render {

class FrameRender {
  public:
    /// With `tiles`, the frame is the density rule's bands of a larger frame (a tile frame,
    /// timed only): its local pixels are the plan's, in its order; camera rays, random keys
    /// and the timing model's warm-up follow the plan (tile_timing.h).
    FrameRender(const RenderContext& context, const RenderSettings& settings,
                const traversal::DensityPlan* tiles = nullptr);
    FrameRender(const FrameRender&) = delete;
    FrameRender& operator=(const FrameRender&) = delete;

    RayTracer& tracer() { return m_tracer; }
    std::size_t pixel_count() const { return m_pixel_count; }
    /// Sample `sample`'s camera rays, one per pixel, under the random key both renderers use
    /// (seed, bounce 0, sample), so exact and LOD renders of either mode share them; `count`
    /// pixels from local pixel `first` only, the same rays as in the whole batch.
    std::vector<BvhTraversalRay> camera_rays(int sample, size_t first = 0,
                                             size_t count = SIZE_MAX) const;
    /// Pixels a pass traces at once: a tile frame's in pieces (it is large and only timed),
    /// another frame's all together.
    std::size_t piece_pixels() const {
        return m_tiles ? std::max<std::size_t>(1, m_context.tile_piece_rays) : m_pixel_count;
    }
    /// An image of the frame's size, all black (a tile frame: one row of its local pixels).
    Image blank_image() const;
    /// The pixel index of local pixel i in its frame: the random keys' pixel.
    uint32_t key_pixel(size_t i) const {
        return m_key_pixels.empty() ? static_cast<uint32_t>(i) : m_key_pixels[i];
    }

    /// The result: `image` (the samples' mean), the counters and costs, the timing model's
    /// frame and the render's wall time. The tracer must not be used afterwards.
    RenderResult finish(Image image);

  private:
    const RenderContext& m_context;
    const RenderSettings& m_settings;
    const traversal::DensityPlan* m_tiles;
    std::vector<uint32_t> m_key_pixels;  // tile frame: local pixel -> frame pixel
    std::vector<uint8_t> m_warm;         // tile frame: local pixel only warms the caches
    std::chrono::steady_clock::time_point m_start;
    std::size_t m_pixel_count;
    RenderResult m_result;  // before m_tracer, which holds references into it
    RayTracer m_tracer;
};

}  // namespace bvhsim::render
