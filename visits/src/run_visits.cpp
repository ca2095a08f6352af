#include "bvhsim/visits/run_visits.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "bvhsim/traversal/parallel_for.h"

namespace bvhsim::visits {
namespace {

// Walks are done in slices so memory stays bounded whatever the batch size.
constexpr size_t kSlice = 16384;

uint64_t mix(uint64_t h, uint32_t word) {
    h ^= word;
    h *= 0x100000001b3ull;  // FNV-1a 64 prime
    return h;
}

uint32_t bits(float f) {
    uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

std::string where(uint64_t batch, const BatchView& view, size_t ray) {
    return "batch " + std::to_string(batch) + " (" + view.ray_type + ", bounce " +
           std::to_string(view.bounce) + ") ray " + std::to_string(ray);
}

// Throws unless the observed trace reproduces the record of ray i.
void check_observation(uint64_t batch, const BatchView& view, size_t i,
                       const RayObservation& seen) {
    if (!view.stream_offsets.empty()) {
        const uint64_t begin = view.stream_offsets[i], end = view.stream_offsets[i + 1];
        bool same = end - begin == seen.fetches.size();
        for (uint64_t k = 0; same && k < seen.fetches.size(); ++k)
            same = view.stream_pointers[begin + k] == seen.fetches[k].node;
        if (!same)
            throw VisitMismatch(
                where(batch, view, i) +
                ": the observed trace's instruction stream differs from the record");
    }
    if (std::memcmp(&seen.counters, &view.counters[i], sizeof seen.counters) != 0)
        throw VisitMismatch(where(batch, view, i) + ": the observed trace's counters differ");
    // Bits, not values: NaN and -0 included.
    if (std::memcmp(&seen.hit, &view.hits[i], sizeof seen.hit) != 0)  // NOLINT
        throw VisitMismatch(where(batch, view, i) + ": the observed trace's hit differs");
}

}  // namespace

uint64_t ray_key(const BvhTraversalRay& ray) {
    uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a 64 offset basis
    for (float v : ray.origin) h = mix(h, bits(v));
    for (float v : ray.dir) h = mix(h, bits(v));
    h = mix(h, bits(ray.extent));
    return mix(h, ray.flags & BVH_RAY_ANY_HIT);
}

void RatioHistogram::add(float ratio) {
    if (std::isnan(ratio)) return;
    const double bin =
        std::floor((std::log10(static_cast<double>(ratio)) - kLowLog10) * kBinsPerDecade);
    counts[static_cast<int>(std::clamp(bin, 0.0, static_cast<double>(kBins - 1)))] += 1;
}

double RatioHistogram::edge(int i) {
    return std::pow(10.0, kLowLog10 + i / kBinsPerDecade);
}

void VisitCollector::add_batch(const BatchView& batch) {
    if (batch.counters.size() != batch.rays.size() || batch.hits.size() != batch.rays.size() ||
        (!batch.stream_offsets.empty() && batch.stream_offsets.size() != batch.rays.size() + 1))
        throw VisitMismatch("batch " + std::to_string(m_batches) + ": inconsistent array sizes");
    uint32_t& ordinal = m_ordinals[{batch.ray_type, batch.bounce}];
    const auto group = static_cast<uint32_t>(m_run.groups.size());
    m_run.groups.push_back({batch.ray_type, batch.bounce, ordinal++});
    std::vector<RayObservation> observations(std::min(kSlice, batch.rays.size()));
    for (size_t first = 0; first < batch.rays.size(); first += kSlice) {
        const size_t count = std::min(kSlice, batch.rays.size() - first);
        traversal::parallel_for(count, m_threads, 256, [&](size_t k) {
            observe_ray(m_setup, batch.rays[first + k], observations[k]);
            check_observation(m_batches, batch, first + k, observations[k]);
        });
        for (size_t k = 0; k < count; ++k)  // in ray order: deterministic
            add_ray(group, static_cast<uint32_t>(first + k), batch.rays[first + k],
                    observations[k]);
    }
    ++m_batches;
}

void VisitCollector::add_ray(uint32_t group, uint32_t index, const BvhTraversalRay& ray,
                             const RayObservation& seen) {
    RayRecord record;
    record.group = group;
    record.index = index;
    record.key = ray_key(ray);
    record.box_fetches = seen.counters.box_fetches;
    record.tri_fetches = seen.counters.tri_fetches;
    record.proxies = seen.counters.proxies;
    record.hit = seen.hit.kind != BVH_HIT_NONE;
    m_run.rays.push_back(record);
    m_run.box_fetches += record.box_fetches;
    m_run.tri_fetches += record.tri_fetches;
    m_run.proxies += record.proxies;
    m_run.proxy_passes += seen.counters.proxy_passes;
    m_run.coverage_reads += seen.counters.coverage_reads;
    m_run.lod_tests += seen.candidate_depths.size();
    std::vector<DepthRow>& type_rows = m_run.by_type_depth[m_run.groups[group].ray_type];
    auto rows_at = [](std::vector<DepthRow>& rows, uint16_t depth) -> DepthRow& {
        if (depth >= rows.size()) rows.resize(depth + 1u);
        return rows[depth];
    };
    for (const FetchEvent& fetch : seen.fetches) {
        for (DepthRow* row :
             {&rows_at(m_run.by_depth, fetch.depth), &rows_at(type_rows, fetch.depth)}) {
            if (fetch.coverage_read) {
                row->coverage_reads += 1;
                continue;
            }
            (fetch.box ? row->box_fetches : row->tri_fetches) += 1;
            row->origin_inside_fetches += fetch.origin_inside;
        }
        if (fetch.coverage_read) continue;  // a table read: no node fetched
        NodeFetches& node = m_run.nodes[fetch.node];
        if (node.fetches++ == 0) {
            node.depth = fetch.depth;
            node.box = fetch.box;
            node.diagonal = fetch.diagonal;
        }
    }
    for (const ProxyEvent& proxy : seen.proxies) {
        rows_at(m_run.by_depth, proxy.depth).proxies += 1;
        rows_at(type_rows, proxy.depth).proxies += 1;
        m_run.accepted.push_back(proxy);
    }
    for (float ratio : seen.candidate_ratios) m_run.candidate_ratios.add(ratio);
    for (uint16_t depth : seen.candidate_depths) {
        rows_at(m_run.by_depth, depth).lod_tests += 1;
        rows_at(type_rows, depth).lod_tests += 1;
    }
    for (uint16_t depth : seen.pass_depths) {
        rows_at(m_run.by_depth, depth).proxy_passes += 1;
        rows_at(type_rows, depth).proxy_passes += 1;
    }
}

}  // namespace bvhsim::visits
