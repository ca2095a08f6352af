// ray_tracer.h: one wavefront step: hand a ray batch to the traversal backend, time it, and
// book its cost per ray type and bounce and per pixel (for the heatmaps).
#pragma once

#include <span>

#include "backends/traversal_backend.h"
#include "render/heatmap.h"
#include "render/ray_stats.h"
#include "render/render_settings.h"

namespace bvhsim::render {

class RayTracer {
  public:
    RayTracer(const RenderContext& context, RenderCost& cost, PixelCounters& pixels)
        : m_context(context), m_cost(cost), m_pixels(pixels) {}

    /// Traces `rays`; ray i belongs to pixel `pixel_of[i]`. The result stays valid until the
    /// next call.
    const traversal::TraversalResult& trace(std::span<const BvhTraversalRay> rays,
                                            std::span<const uint32_t> pixel_of, RayType type,
                                            int bounce);
    /// Books proxy triangle-range reads (DESIGN §7: one extra 128 B fetch each).
    void add_range_fetches(RayType type, int bounce, uint64_t count);
    RenderCost& cost() { return m_cost; }

  private:
    void observe(const traversal::NodeImageView& view, std::span<const BvhTraversalRay> rays,
                 RayType type, int bounce, RayCost& cost);

    const RenderContext& m_context;
    RenderCost& m_cost;
    PixelCounters& m_pixels;
    traversal::TraversalResult m_result;
    traversal::TraversalResult m_streams;
};

}  // namespace bvhsim::render
