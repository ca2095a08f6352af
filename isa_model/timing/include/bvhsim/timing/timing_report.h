// What one run of the timing model reports (isa_model/timing/README.md, docs/cli.md). Counters are
// plain members filled once by simulate(); ratios are defined once, as member functions; to_json()
// writes the stable keys listed in isa_model/timing/README.md.
#pragma once

#include <array>
#include <cstdint>

#include <nlohmann/json_fwd.hpp>

#include "bvhsim/timing/cache_hierarchy.h"
#include "bvhsim/timing/timing_config.h"

namespace bvhsim::timing {

/// Where the time of the wave instructions went. Each wave iteration spans from the cycle its
/// wave became ready for ALU work (the wave's start, or the previous instruction's result) to
/// the cycle its result is back, and that span is cut into consecutive phases:
///   alu_wait  waiting for the wave's SIMD (another resident wave is using it)
///   alu       the loop's ALU cycles (TimingConfig::alu_cycles_per_iteration)
///   l0_wait   issued, waiting for the CU's L0 tag port (another wave's lookups)
///   memory    first L0 lookup to the last line's data, booked to the level that served the
///             line arriving last (ties: the farther level)
///   ra_wait   data back, waiting for the CU's ray accelerator
///   ra        first RA operation to the last result (one cycle per active lane + pipeline)
/// The phases of all iterations of a wave add up to the wave's lifetime exactly.
struct LatencyBreakdown {
    uint64_t alu_wait = 0;
    uint64_t alu = 0;
    uint64_t l0_wait = 0;
    std::array<uint64_t, kMemoryLevels> memory{};  // indexed by MemoryLevel
    uint64_t ra_wait = 0;
    uint64_t ra = 0;
    uint64_t total() const;
};

/// What bounds a run's cycles (TimingReport::regime; the rule in isa_model/timing/README.md).
struct Regime {
    double waves_per_slot = 0.0;       ///< waves / resident wave slots
    double total_over_balanced = 0.0;  ///< total cycles / (summed wave lifetimes / slots)
    double ra_utilisation = 0.0;
    double dram_bytes_per_cycle = 0.0;
    double infinity_cache_hit_rate = 0.0;
    /// "memory" (DRAM at >= kBoundFraction of its bandwidth), else "ray accelerator" (RA
    /// utilisation >= kBoundFraction), else "latency".
    const char* bound = "latency";
    static constexpr double kBoundFraction = 0.8;
};

struct TimingReport {
    bool lod = false;  ///< the streams used the extended instruction
    uint64_t rays = 0;
    uint64_t waves = 0;
    uint64_t dispatches = 1;  ///< dispatches summed into this report (a frame: all of them)
    /// The modeled machine after gpu.scale (config keeps the full GPU's values).
    ScaledGpu gpu;
    /// Cycle the last wave finished (0 for no instructions).
    uint64_t total_cycles = 0;
    /// Sum over waves of (finish - start), cycles.
    uint64_t wave_cycles = 0;

    uint64_t lane_instructions = 0;      ///< one per active lane per wave instruction
    uint64_t wave_instructions = 0;      ///< one per wave iteration
    uint64_t box_instructions = 0;       ///< lane instructions on box16/box32 nodes
    uint64_t triangle_instructions = 0;  ///< lane instructions on triangle nodes
    uint64_t user_instructions = 0;      ///< lane instructions on user nodes (types 6-7)
    uint64_t node_fetches = 0;           ///< distinct nodes per wave instruction, summed
    /// Bytes of those nodes (box32 128, box16 and triangle 64; range records included): what
    /// the format's node sizes make the wave request, before lines round it up.
    uint64_t node_bytes = 0;
    uint64_t range_reads = 0;   ///< range reads (type 7 entries), one per lane
    uint64_t unique_lines = 0;  ///< distinct 128 B lines touched by the whole batch

    /// Ray accelerator cycles with an operation entering the pipeline, summed over CUs
    /// (= lane_instructions: one operation per active lane that is not a range read).
    uint64_t ra_busy_cycles = 0;
    std::array<CacheLevelStats, kMemoryLevels> cache{};  // indexed by MemoryLevel; DRAM: hits
    LatencyBreakdown latency;
    TimingConfig config;

    double cycles_per_ray() const;  ///< total_cycles / rays
    double time_seconds() const;    ///< total_cycles at config.clock_ghz
    /// compute_units * total_cycles - ra_busy_cycles: every CU's RA over the whole run.
    uint64_t ra_idle_cycles() const;
    double ra_utilisation() const;  ///< ra_busy / (gpu.compute_units * total_cycles)
    uint64_t wave_slots() const;    ///< gpu.compute_units * config.waves_per_cu
    Regime regime() const;
    /// Adds another dispatch's counters (a frame's dispatches run one after another: cycles
    /// add up). Both must come from the same configuration.
    void add(const TimingReport& other);
    /// lane_instructions / (wave_instructions * 32): 1 without divergence.
    double simt_efficiency() const;

    /// {"lod", "rays", "waves", "cycles": {"total", "per_ray", "mean_wave"}, "time_seconds",
    ///  "ra": {...}, "cache": {"l0": {...}, ..., "dram": {...}, "unique_lines"}, "fetches",
    ///  "simt_efficiency", "instructions": {...}, "latency": {...}, "config": {...}}.
    nlohmann::json to_json() const;
};

/// {"waves_per_slot", "total_over_balanced", "ra_utilisation", "dram_bytes_per_cycle",
///  "infinity_cache_hit_rate", "bound"}.
nlohmann::json regime_json(const Regime& regime);

/// {"baseline": b.to_json(), "exact": b.to_json(), "lod": l.to_json(), "relative": {"cycles",
/// "time_seconds", "lane_instructions", "node_fetches", "node_bytes", "line_fetches",
/// "dram_accesses"}}, each relative value lod / exact (null where the exact frame's is 0).
/// "exact" is the render JSON's name of the exact frame; "baseline", the same object, is kept
/// for older readers.
nlohmann::json compare_reports(const TimingReport& baseline, const TimingReport& lod);

}  // namespace bvhsim::timing
