#include "frame_render.h"

#include <utility>

#include "bvhsim/traversal/ray_batches.h"

namespace bvhsim::render {
namespace {

RenderResult empty_result(const RenderSettings& settings) {
    RenderResult result;
    result.pixels = PixelCounters(settings.width, settings.height);
    return result;
}

}  // namespace

FrameRender::FrameRender(const RenderContext& context, const RenderSettings& settings)
    : m_context(context),
      m_settings(settings),
      m_start(std::chrono::steady_clock::now()),
      m_pixel_count(static_cast<std::size_t>(settings.width) *
                    static_cast<std::size_t>(settings.height)),
      m_result(empty_result(settings)),
      m_tracer(
          context, m_result.cost, m_result.pixels,
          static_cast<uint64_t>(m_pixel_count) * static_cast<uint64_t>(settings.spp),
          settings.policy.angle_degrees > 0.0f ? settings.policy.accept.extra_test_cycles() : 0u) {}

std::vector<BvhTraversalRay> FrameRender::camera_rays(int sample) const {
    const traversal::RandomKey key{m_settings.seed, 0, static_cast<uint32_t>(sample), 0};
    return traversal::camera_rays(m_context.scene->camera, m_settings.width, m_settings.height,
                                  key);
}

RenderResult FrameRender::finish(Image image) {
    m_result.timing = m_tracer.finish();
    m_result.sensitivity_cycles = m_tracer.sensitivity_cycles();
    m_result.image = std::move(image);
    m_result.render_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    return std::move(m_result);
}

}  // namespace bvhsim::render
