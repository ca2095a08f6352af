// frame_render.h: what both renderers do around their passes: the result with its per-pixel
// counters, the tracer that fills them, the frame's timing at the end and the wall clock.
#pragma once

#include <chrono>
#include <cstddef>

#include "bvhsim/render/ray_tracer.h"
#include "bvhsim/render/renderers.h"

namespace bvhsim::render {

class FrameRender {
  public:
    FrameRender(const RenderContext& context, const RenderSettings& settings);
    FrameRender(const FrameRender&) = delete;
    FrameRender& operator=(const FrameRender&) = delete;

    RayTracer& tracer() { return m_tracer; }
    std::size_t pixel_count() const { return m_pixel_count; }
    /// Sample `sample`'s camera rays, one per pixel, under the random key both renderers use
    /// (seed, bounce 0, sample), so exact and LOD renders of either mode share them.
    std::vector<BvhTraversalRay> camera_rays(int sample) const;
    /// An image of the frame's size, all black.
    Image blank_image() const { return Image(m_settings.width, m_settings.height); }

    /// The result: `image` (the samples' mean), the counters and costs, the timing model's
    /// frame and the render's wall time. The tracer must not be used afterwards.
    RenderResult finish(Image image);

  private:
    const RenderContext& m_context;
    const RenderSettings& m_settings;
    std::chrono::steady_clock::time_point m_start;
    std::size_t m_pixel_count;
    RenderResult m_result;  // before m_tracer, which holds references into it
    RayTracer m_tracer;
};

}  // namespace bvhsim::render
