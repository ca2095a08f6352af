// ray_stats.h: what a render's rays cost, per ray type and bounce (docs/cli.md: the
// `by_ray_type` object of stats.json), and the totals over every ray type.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

namespace bvhsim::render {

/// The kinds of ray batch a render traces.
enum class RayType {
    kCamera,  ///< primary rays, exact (closest hit)
    kAo,      ///< ambient-occlusion rays (any-hit, cone theta = T)
    kBounce,  ///< path-tracing continuation rays (closest hit, the docs/traversal.md §2-3 cone
              ///< schedule)
    kShadow,  ///< next-event shadow rays to the area lights (any-hit, exact)
};
const char* ray_type_name(RayType type);

/// The cost of a set of rays.
struct RayCost {
    uint64_t rays = 0;
    uint64_t box_fetches = 0;    ///< box node instructions (one node read per lane each)
    uint64_t tri_fetches = 0;    ///< triangle node instructions
    uint64_t range_fetches = 0;  ///< proxy triangle-range reads (one 128 B read each, §7)
    uint64_t proxies = 0;
    /// The coverage LOD policy's (docs/lod_policies.md §6): accepted children drawn out and
    /// passed by, and box nodes whose coverage-table entry was read; 0 under any other policy.
    uint64_t proxy_passes = 0;
    uint64_t coverage_reads = 0;
    uint64_t stack_overflows = 0;
    uint64_t misses = 0;             ///< rays that hit nothing (neither a triangle nor a proxy)
    double traversal_seconds = 0.0;  ///< wall time of the backend's trace calls
    /// Modeled cycles of the batches' instruction streams (isa_model/timing), summed: the
    /// batches of a wavefront render run one after another. Only with timing on.
    uint64_t cycles = 0;
    /// Modeled wave lifetimes (start to finish) summed over waves: the work the waves occupy
    /// the GPU for, insensitive to how the last waves line up (cycles is the critical path).
    uint64_t wave_cycles = 0;
    uint64_t lane_instructions = 0;  ///< the timing model's lane instructions (= box + tri fetches)
    bool timed = false;

    void add(const RayCost& other);
    /// Reads of node memory by lanes: box and triangle instructions, and range reads.
    uint64_t fetches() const { return box_fetches + tri_fetches + range_fetches; }
    nlohmann::ordered_json to_json() const;
};

/// Costs keyed by ray type and bounce (the bounce of the path vertex the ray leaves).
class RenderCost {
  public:
    RayCost& at(RayType type, int bounce) { return m_costs[{type, bounce}]; }
    /// All ray types together.
    RayCost total() const;
    /// Every ray type together per bounce index: bounce b's dispatches (path tracing: its
    /// camera or bounce rays and its shadow rays; AO: 0 the camera rays, 1 the AO rays).
    std::map<int, RayCost> by_bounce() const;
    /// Costs of every (type, bounce) entry, for merging a timed frame's cycles into a render.
    const std::map<std::pair<RayType, int>, RayCost>& entries() const { return m_costs; }
    /// {"box_fetches": .., ..., "by_ray_type": {"camera": {.., "by_bounce": {"0": {..}}}}}.
    nlohmann::ordered_json to_json() const;

  private:
    std::map<std::pair<RayType, int>, RayCost> m_costs;
};

}  // namespace bvhsim::render
