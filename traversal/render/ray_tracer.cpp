#include "render/ray_tracer.h"

#include <algorithm>
#include <chrono>

#include "bvhsim/timing/simulate.h"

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
    if (m_context.timing || m_context.on_batch) observe(view, rays, type, bounce, cost);
    for (size_t i = 0; i < rays.size(); ++i) {
        const BvhRayCounters& c = m_result.counters[i];
        cost.box_fetches += c.box_fetches;
        cost.tri_fetches += c.tri_fetches;
        cost.proxies += c.proxies;
        cost.stack_overflows += c.stack_overflows;
        cost.misses += m_result.hits[i].kind == BVH_HIT_NONE;
        m_pixels.box_fetches[pixel_of[i]] += c.box_fetches;
        m_pixels.tri_fetches[pixel_of[i]] += c.tri_fetches;
    }
    return m_result;
}

// A second, untimed pass records the instruction streams (the timed pass above does not
// record, so traversal_seconds measures traversal alone); they feed the timing model and the
// batch observer. The recorded hits and counters are the timed pass's, bit for bit.
void RayTracer::observe(const traversal::NodeImageView& view, std::span<const BvhTraversalRay> rays,
                        RayType type, int bounce, RayCost& cost) {
    traversal::TraversalOptions options;
    options.record_streams = true;
    m_context.backend->trace(view, rays, options, m_streams);
    if (m_context.on_batch) m_context.on_batch(type, bounce, rays, m_streams);
    if (!m_context.timing) return;
    timing::InstructionStreams streams;
    streams.offsets = m_streams.stream_offsets;
    streams.node_pointers = m_streams.stream_pointers;
    streams.lod = std::any_of(rays.begin(), rays.end(), [](const BvhTraversalRay& ray) {
        return (ray.flags & BVH_RAY_LOD) != 0;
    });
    const timing::TimingReport report = timing::simulate(streams, *m_context.timing);
    cost.cycles += report.total_cycles;
    cost.wave_cycles += report.wave_cycles;
    cost.lane_instructions += report.lane_instructions;
    cost.timed = true;
}

void RayTracer::add_range_fetches(RayType type, int bounce, uint64_t count) {
    m_cost.at(type, bounce).range_fetches += count;
}

}  // namespace bvhsim::render
