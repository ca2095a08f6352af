// run_visits.h: the node-visit statistics of one run (the exact or the LOD traversal of a
// workload, a render or a trace), gathered batch by batch from observed traces (ray_observation.h)
// that must reproduce the recorded instruction streams, counters and hits exactly.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "bvhsim/visits/ray_observation.h"

namespace bvhsim::visits {

/// An observed trace that does not reproduce the record (wrong image, options or a tampered trace).
class VisitMismatch : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// One ray's summary, enough to pair it with the other run's ray and to classify it.
struct RayRecord {
    uint32_t group = 0;  ///< index into RunVisits::groups: ray type, bounce and batch ordinal
    uint32_t index = 0;  ///< the ray's index within its batch
    uint64_t key = 0;    ///< hash of origin, direction, extent and any-hit flag
    uint32_t box_fetches = 0, tri_fetches = 0, proxies = 0;
    uint8_t hit = 0;  ///< ended with a hit (triangle or proxy)
};

struct BatchGroup {
    std::string ray_type;
    uint32_t bounce = 0;
    uint32_t ordinal = 0;  ///< how many batches of this type and bounce came before
};

struct DepthRow {
    uint64_t box_fetches = 0, tri_fetches = 0, origin_inside_fetches = 0, proxies = 0;
    /// LOD tests made on children at this depth: the hit children the acceptance policy's
    /// size test judged (no emitter below, origin outside); `proxies` of them were accepted
    /// (taken as hits) and, under the coverage policy with miss=pass, `proxy_passes` passed by.
    uint64_t lod_tests = 0;
    uint64_t proxy_passes = 0;
    /// Coverage-table reads after box nodes at this depth (docs/lod_policies.md §6).
    uint64_t coverage_reads = 0;
};

struct NodeFetches {
    uint64_t fetches = 0;
    uint16_t depth = 0;
    uint8_t box = 0;
    float diagonal = 0.0f;
};

/// Log-spaced bins of the size-test ratio, 8 per decade from 10^-2 to 10^4; values outside
/// go to the first or last bin.
struct RatioHistogram {
    static constexpr int kBins = 48;
    static constexpr double kLowLog10 = -2.0, kBinsPerDecade = 8.0;
    uint64_t counts[kBins] = {};
    void add(float ratio);
    static double edge(int i);  ///< lower edge of bin i (i = kBins: the top edge)
};

struct RunVisits {
    std::vector<BatchGroup> groups;
    std::vector<RayRecord> rays;
    std::vector<DepthRow> by_depth;
    std::map<std::string, std::vector<DepthRow>> by_type_depth;  ///< by_depth per ray type
    std::vector<ProxyEvent> accepted;
    std::unordered_map<uint32_t, NodeFetches> nodes;
    RatioHistogram candidate_ratios;
    uint64_t box_fetches = 0, tri_fetches = 0, proxies = 0;
    uint64_t lod_tests = 0, proxy_passes = 0, coverage_reads = 0;
};

/// The arrays of one traced batch, as a TraversalResult or a trace block holds them.
struct BatchView {
    std::string ray_type;
    uint32_t bounce = 0;
    std::span<const BvhTraversalRay> rays;
    std::span<const BvhRayCounters> counters;
    std::span<const BvhTraversalHit> hits;
    std::span<const uint64_t> stream_offsets;  ///< rays + 1, or empty: counters and hits only
    std::span<const uint32_t> stream_pointers;
};

class VisitCollector {
  public:
    VisitCollector(const TraceSetup& setup, unsigned threads)
        : m_setup(setup), m_threads(threads) {}
    /// Observes every ray of the batch and adds it; throws VisitMismatch naming the batch and
    /// ray when its observed trace differs from the record.
    void add_batch(const BatchView& batch);
    /// Traces the following batches on `coverage` as the image's coverage table (a trace's,
    /// built when its first coverage-policy rays arrive); it must outlive the collector's use.
    void use_coverage(std::span<const uint32_t> coverage) {
        m_setup.memory.coverage = coverage.data();
        m_setup.memory.coverage_word_count = coverage.size();
    }
    const RunVisits& visits() const { return m_run; }
    RunVisits take() { return std::move(m_run); }

  private:
    void add_ray(uint32_t group, uint32_t index, const BvhTraversalRay& ray,
                 const RayObservation& walk);
    TraceSetup m_setup;
    unsigned m_threads = 0;
    RunVisits m_run;
    std::map<std::pair<std::string, uint32_t>, uint32_t> m_ordinals;
    uint64_t m_batches = 0;
};

/// The pairing key of a ray: the same query in both runs has the same key.
uint64_t ray_key(const BvhTraversalRay& ray);

}  // namespace bvhsim::visits
