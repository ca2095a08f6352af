#include "bvhsim/render/ray_tracer.h"

#include <algorithm>
#include <chrono>

#include "bvh_layout.h"  // isa_model/core/
#include "bvhsim/render/phase_clock.h"
#include "bvhsim/traversal/parallel_for.h"

namespace bvhsim::render {

bool shades_hits(RayType type) {
    return type == RayType::kCamera || type == RayType::kBounce;
}

// A box32's range is in its second 64 B (bytes 112..119); a box16's is its range record, read
// at the record's address (the 64 B slot of the table that holds it: the timing model fetches
// the 128 B line around it); a triangle node is its own range.
uint32_t range_read_pointer(const BvhTraversalHit& hit, uint64_t range_table_offset) {
    const uint32_t type = bvh_node_type(hit.node);
    if (type == BVH_NODE_BOX16 && range_table_offset != 0) {
        const uint64_t record_byte = 4 * bvh_range_record_word(range_table_offset / 4, hit.node);
        return bvh_make_node_pointer(record_byte & ~uint64_t{63}, timing::kRangeReadType);
    }
    const bool box = type == BVH_NODE_BOX32;
    return bvh_make_node_pointer(bvh_node_byte_offset(hit.node) + (box ? 64 : 0),
                                 timing::kRangeReadType);
}

namespace {
// The configuration with the acceptance policy's extra cycles on every LOD box test.
timing::TimingConfig with_policy_cycles(timing::TimingConfig config, uint64_t policy_cycles) {
    config.lod_extra_latency_cycles += policy_cycles;
    return config;
}
}  // namespace

RayTracer::RayTracer(const RenderContext& context, RenderCost& cost, PixelCounters& pixels,
                     uint64_t frame_rays, uint64_t policy_cycles)
    : m_context(context), m_cost(cost), m_pixels(pixels) {
    if (!m_context.timing) return;
    m_frame = std::make_unique<timing::FrameSimulator>(
        with_policy_cycles(*m_context.timing, policy_cycles), frame_rays);
    if (m_context.sensitivity)
        for (const auto& variant : *m_context.sensitivity)
            m_variants.push_back(std::make_unique<timing::FrameSimulator>(
                with_policy_cycles(variant.config,
                                   timing::variant_policy_cycles(variant, policy_cycles)),
                frame_rays));
}

RayTracer::~RayTracer() = default;

const traversal::TraversalResult& RayTracer::trace(std::span<const BvhTraversalRay> rays,
                                                   std::span<const uint32_t> pixel_of, RayType type,
                                                   int bounce) {
    m_result.hits.clear();
    m_result.counters.clear();
    if (rays.empty()) return m_result;
    const traversal::NodeImageView view{m_context.image->words, m_context.image->root_pointer(),
                                        m_context.image->coverage};
    const auto start = std::chrono::steady_clock::now();
    if (m_one_pass && m_frame)
        trace_tiles(view, rays, pixel_of, type, bounce);
    else
        m_context.backend->trace(view, rays, {}, m_result);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    RayCost& cost = m_cost.at(type, bounce);
    cost.traversal_seconds += seconds;
    cost.rays += rays.size();
    if (!m_one_pass && (m_frame || m_context.on_batch)) observe(view, rays, pixel_of, type, bounce);
    for (size_t i = 0; i < rays.size(); ++i) {
        const BvhRayCounters& c = m_result.counters[i];
        cost.box_fetches += c.box_fetches;
        cost.tri_fetches += c.tri_fetches;
        cost.proxies += c.proxies;
        cost.proxy_passes += c.proxy_passes;
        cost.coverage_reads += c.coverage_reads;
        cost.stack_overflows += c.stack_overflows;
        cost.misses += m_result.hits[i].kind == BVH_HIT_NONE;
        m_pixels.box_fetches[pixel_of[i]] += c.box_fetches;
        m_pixels.tri_fetches[pixel_of[i]] += c.tri_fetches;
    }
    return m_result;
}

// A tile frame's batch: one pass that records the streams, in pieces of tile_piece_rays, each
// fed to the model before the next is traced, so that memory holds one piece's streams (the
// model gives the same bits however its streams are split). Hits and counters are those of a
// pass without recording, bit for bit.
void RayTracer::trace_tiles(const traversal::NodeImageView& view,
                            std::span<const BvhTraversalRay> rays,
                            std::span<const uint32_t> pixel_of, RayType type, int bounce) {
    const size_t piece = std::max<size_t>(1, m_context.tile_piece_rays);
    open_dispatch(rays, type, bounce);
    m_result.hits.resize(rays.size());
    m_result.counters.resize(rays.size());
    traversal::TraversalOptions options;
    options.record_streams = true;
    for (size_t first = 0; first < rays.size(); first += piece) {
        const size_t count = std::min(piece, rays.size() - first);
        m_context.backend->trace(view, rays.subspan(first, count), options, m_streams);
        std::copy(m_streams.hits.begin(), m_streams.hits.end(), m_result.hits.begin() + first);
        std::copy(m_streams.counters.begin(), m_streams.counters.end(),
                  m_result.counters.begin() + first);
        feed_streams(type, pixel_of.subspan(first, count));
    }
}

// One more, untimed pass records the instruction streams (the timed pass above does not
// record, so traversal_seconds measures traversal alone); they feed the timing model and the
// batch observer. The recorded hits and counters are the timed pass's, bit for bit.
void RayTracer::observe(const traversal::NodeImageView& view, std::span<const BvhTraversalRay> rays,
                        std::span<const uint32_t> pixel_of, RayType type, int bounce) {
    traversal::TraversalOptions options;
    options.record_streams = true;
    m_context.backend->trace(view, rays, options, m_streams);
    if (m_context.on_batch) m_context.on_batch(type, bounce, rays, m_streams);
    if (!m_frame) return;
    open_dispatch(rays, type, bounce);
    feed_streams(type, pixel_of);
}

// A batch of a new pass ends the open dispatch and opens the pass's.
void RayTracer::open_dispatch(std::span<const BvhTraversalRay> rays, RayType type, int bounce) {
    const std::pair<RayType, int> pass{type, bounce};
    if (m_dispatch == pass) return;
    end_dispatch();
    // MODEL: a dispatch runs the extended instruction when its first rays use it (every
    // ray of a pass has the same cone rule, docs/traversal.md §2-3).
    const bool lod = std::any_of(rays.begin(), rays.end(), [](const BvhTraversalRay& ray) {
        return (ray.flags & BVH_RAY_LOD) != 0;
    });
    m_frame->begin_dispatch(lod);
    for (auto& variant : m_variants) variant->begin_dispatch(lod);
    m_dispatch = pass;
}

// m_streams (with the range reads of shaded hits) into the open dispatch.
void RayTracer::feed_streams(RayType type, std::span<const uint32_t> pixel_of) {
    const bool shaded = shades_hits(type);
    if (shaded) add_range_reads();
    const auto& offsets = shaded ? m_model_offsets : m_streams.stream_offsets;
    const auto& pointers = shaded ? m_model_pointers : m_streams.stream_pointers;
    feed(offsets, pointers, pixel_of);
}

// The streams into the open dispatch: timed, except the runs of rays whose pixel only warms
// the caches (a tile frame's warm-up rows). A warm run's lines (timing::warm_lines, made once
// for every model) wait until the next timed ray or the dispatch's end, joined with the runs
// after it (timing::concatenate), so that a warm-up traced in pieces warms as one. The band's
// variants are independent models of the same streams, each writing only its own state: they
// run on the host's shading threads, and each gives the cycles it would alone.
void RayTracer::feed(std::span<const uint64_t> offsets, std::span<const uint32_t> pointers,
                     std::span<const uint32_t> pixel_of) {
    const size_t rays = offsets.size() - 1;
    for (size_t first = 0; first < rays;) {
        const bool warm = !m_warm.empty() && m_warm[pixel_of[first]] != 0;
        size_t end = first + 1;
        while (end < rays && (!m_warm.empty() && m_warm[pixel_of[end]] != 0) == warm) ++end;
        const auto part_offsets = offsets.subspan(first, end - first + 1);
        const auto part_pointers =
            pointers.subspan(offsets[first] - offsets[0], offsets[end] - offsets[first]);
        first = end;
        if (warm) {
            const PhaseTimer model(Phase::kTimingModel);
            timing::WarmLines lines = timing::warm_lines(part_offsets, part_pointers);
            m_pending_warm = std::make_shared<const timing::WarmLines>(
                m_pending_warm ? timing::concatenate(*m_pending_warm, lines) : std::move(lines));
            continue;
        }
        flush_warm();
        {
            const PhaseTimer model(Phase::kTimingModel);
            m_frame->append(part_offsets, part_pointers);
        }
        const PhaseTimer band(Phase::kSensitivity);
        traversal::parallel_for(m_variants.size(), m_context.threads, 1, [&](size_t i) {
            m_variants[i]->append(part_offsets, part_pointers);
        });
    }
}

// The pending warm-up lines into every model's open dispatch.
void RayTracer::flush_warm() {
    if (!m_pending_warm) return;
    {
        const PhaseTimer model(Phase::kTimingModel);
        m_frame->warm(m_pending_warm);
    }
    const PhaseTimer band(Phase::kSensitivity);
    for (auto& variant : m_variants) variant->warm(m_pending_warm);
    m_pending_warm.reset();
}

// Shaded proxy hits read their triangle range (shades_hits, range_read_pointer). MODEL: the
// lane issues that read right after its traversal, as a memory access with no RA operation.
void RayTracer::add_range_reads() {
    const auto& offsets = m_streams.stream_offsets;
    const auto& pointers = m_streams.stream_pointers;
    m_model_offsets.assign(1, 0);
    m_model_pointers.clear();
    m_model_pointers.reserve(pointers.size());
    for (size_t i = 0; i + 1 < offsets.size(); ++i) {
        m_model_pointers.insert(m_model_pointers.end(),
                                pointers.begin() + static_cast<ptrdiff_t>(offsets[i]),
                                pointers.begin() + static_cast<ptrdiff_t>(offsets[i + 1]));
        const BvhTraversalHit& hit = m_streams.hits[i];
        if (hit.kind == BVH_HIT_PROXY)
            m_model_pointers.push_back(
                range_read_pointer(hit, m_context.image->range_table_offset));
        m_model_offsets.push_back(m_model_pointers.size());
    }
}

void RayTracer::end_dispatch() {
    if (!m_dispatch) return;
    flush_warm();
    const timing::TimingReport report = [&] {
        const PhaseTimer model(Phase::kTimingModel);
        return m_frame->end_dispatch();
    }();
    {
        const PhaseTimer band(Phase::kSensitivity);
        traversal::parallel_for(m_variants.size(), m_context.threads, 1,
                                [&](size_t i) { m_variants[i]->end_dispatch(); });
    }
    RayCost& cost = m_cost.at(m_dispatch->first, m_dispatch->second);
    cost.cycles += report.total_cycles;
    cost.wave_cycles += report.wave_cycles;
    cost.lane_instructions += report.lane_instructions;
    cost.timed = true;
    m_dispatch.reset();
}

std::optional<timing::TimingReport> RayTracer::finish() {
    if (!m_frame) return std::nullopt;
    end_dispatch();
    return m_frame->frame();
}

std::vector<uint64_t> RayTracer::sensitivity_cycles() const {
    std::vector<uint64_t> out;
    for (const auto& variant : m_variants) out.push_back(variant->frame().total_cycles);
    return out;
}

void RayTracer::add_range_fetches(RayType type, int bounce, uint64_t count) {
    m_cost.at(type, bounce).range_fetches += count;
}

}  // namespace bvhsim::render
