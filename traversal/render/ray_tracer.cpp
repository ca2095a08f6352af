#include "render/ray_tracer.h"

#include <chrono>

namespace bvhsim::render {

const traversal::TraversalResult& RayTracer::trace(std::span<const BvhTraversalRay> rays,
                                                   std::span<const uint32_t> pixel_of, RayType type,
                                                   int bounce) {
    m_result.hits.clear();
    m_result.counters.clear();
    if (rays.empty()) return m_result;
    const traversal::NodeImageView view{m_context.image->words, m_context.image->root_pointer()};
    const auto start = std::chrono::steady_clock::now();
    m_context.backend->trace(view, rays, {}, m_result);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    RayCost& cost = m_cost.at(type, bounce);
    cost.traversal_seconds += seconds;
    cost.rays += rays.size();
    for (size_t i = 0; i < rays.size(); ++i) {
        const BvhRayCounters& c = m_result.counters[i];
        cost.box_fetches += c.box_fetches;
        cost.tri_fetches += c.tri_fetches;
        cost.proxies += c.proxies;
        cost.stack_overflows += c.stack_overflows;
        m_pixels.box_fetches[pixel_of[i]] += c.box_fetches;
        m_pixels.tri_fetches[pixel_of[i]] += c.tri_fetches;
    }
    return m_result;
}

void RayTracer::add_range_fetches(RayType type, int bounce, uint64_t count) {
    m_cost.at(type, bounce).range_fetches += count;
}

}  // namespace bvhsim::render
