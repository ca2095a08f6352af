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

    /// The result: `image` (the samples' mean), the counters and costs, the timing model's
    /// frame and the render's wall time. The tracer must not be used afterwards.
    RenderResult finish(Image image);

  private:
    std::chrono::steady_clock::time_point m_start;
    std::size_t m_pixel_count;
    RenderResult m_result;  // before m_tracer, which holds references into it
    RayTracer m_tracer;
};

}  // namespace bvhsim::render
