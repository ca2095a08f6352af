#include "frame_render.h"

#include <algorithm>
#include <utility>

#include "bvhsim/traversal/ray_batches.h"

namespace bvhsim::render {
namespace {

size_t local_pixels(const RenderSettings& settings, const traversal::DensityPlan* tiles) {
    return tiles ? tiles->local_pixels()
                 : static_cast<size_t>(settings.width) * static_cast<size_t>(settings.height);
}

RenderResult empty_result(const RenderSettings& settings, const traversal::DensityPlan* tiles) {
    RenderResult result;
    result.pixels = tiles ? PixelCounters(static_cast<int>(tiles->local_pixels()), 1)
                          : PixelCounters(settings.width, settings.height);
    return result;
}

}  // namespace

FrameRender::FrameRender(const RenderContext& context, const RenderSettings& settings,
                         const traversal::DensityPlan* tiles)
    : m_context(context),
      m_settings(settings),
      m_tiles(tiles),
      m_start(std::chrono::steady_clock::now()),
      m_pixel_count(local_pixels(settings, tiles)),
      m_result(empty_result(settings, tiles)),
      m_tracer(context, m_result.cost, m_result.pixels,
               static_cast<uint64_t>(m_pixel_count) * static_cast<uint64_t>(settings.spp)) {
    if (!tiles) return;
    m_key_pixels.resize(m_pixel_count);
    m_warm.resize(m_pixel_count);
    for (size_t i = 0; i < m_pixel_count; ++i) {
        m_key_pixels[i] = static_cast<uint32_t>(tiles->frame_pixel(i));
        m_warm[i] = tiles->warm_pixel(i) ? 1 : 0;
    }
    m_tracer.set_tile_frame(m_warm);
}

std::vector<BvhTraversalRay> FrameRender::camera_rays(int sample, size_t first,
                                                      size_t count) const {
    const traversal::RandomKey key{m_settings.seed, 0, static_cast<uint32_t>(sample), 0};
    if (!m_tiles)
        return traversal::camera_rays(m_context.scene->camera, m_settings.width, m_settings.height,
                                      key, true, first, count);
    const size_t end = first + std::min(count, m_pixel_count - std::min(first, m_pixel_count));
    std::vector<BvhTraversalRay> out;
    out.reserve(end - std::min(first, end));
    size_t local = 0;  // the band's first local pixel
    for (const traversal::DensityBand& band : m_tiles->bands) {
        const size_t size = band.warm_count + band.count;
        const size_t from = std::max(first, local), to = std::min(end, local + size);
        if (from < to) {
            const auto rays = traversal::camera_rays(
                m_context.scene->camera, m_tiles->frame_width, m_tiles->frame_height, key, true,
                band.first - band.warm_count + (from - local), to - from);
            out.insert(out.end(), rays.begin(), rays.end());
        }
        local += size;
    }
    return out;
}

Image FrameRender::blank_image() const {
    return m_tiles ? Image(static_cast<int>(m_pixel_count), 1)
                   : Image(m_settings.width, m_settings.height);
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
