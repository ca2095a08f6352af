// TimingReport's derived ratios and its JSON form (timing_report.h). Keys are stable: scripts
// and users rely on them (docs/cli.md); add keys, never rename them.
#include <nlohmann/json.hpp>

#include "bvhsim/timing/timing_report.h"

namespace bvhsim::timing {
namespace {

using json = nlohmann::json;

double ratio(uint64_t numerator, uint64_t denominator) {
    return denominator == 0 ? 0.0
                            : static_cast<double>(numerator) / static_cast<double>(denominator);
}

// lod / baseline, or null where the baseline is 0.
json relative(uint64_t lod, uint64_t baseline) {
    return baseline == 0 ? json(nullptr) : json(ratio(lod, baseline));
}

json level_json(const CacheLevelStats& stats) {
    return {{"hits", stats.hits},
            {"merged", stats.merged},
            {"misses", stats.misses},
            {"accesses", stats.accesses()},
            {"hit_rate", stats.hit_rate()}};
}

const CacheLevelStats& level(const TimingReport& report, MemoryLevel which) {
    return report.cache[static_cast<int>(which)];
}

json cache_json(const TimingReport& report) {
    json cache = {{"l0", level_json(level(report, MemoryLevel::kL0))},
                  {"l1", level_json(level(report, MemoryLevel::kL1))},
                  {"l2", level_json(level(report, MemoryLevel::kL2))},
                  {"infinity_cache", level_json(level(report, MemoryLevel::kInfinityCache))},
                  {"unique_lines", report.unique_lines}};
    cache["infinity_cache"]["enabled"] = report.config.infinity_cache_enabled;
    const uint64_t dram_lines = level(report, MemoryLevel::kDram).hits;
    cache["dram"] = {{"accesses", dram_lines}, {"bytes", dram_lines * report.config.line_bytes}};
    return cache;
}

// Cycles per wave instruction, each phase of LatencyBreakdown averaged.
json latency_json(const TimingReport& report) {
    const LatencyBreakdown& latency = report.latency;
    const uint64_t n = report.wave_instructions;
    const auto& memory = latency.memory;
    const auto at = [&](MemoryLevel which) { return ratio(memory[static_cast<int>(which)], n); };
    return {{"unit", "cycles per wave instruction"},
            {"definition",
             "each wave iteration, from its wave being ready for ALU work to its result, cut "
             "into alu_wait, alu, l0_wait, memory (booked to the level of the line that "
             "arrived last), ra_wait, ra; total = the mean iteration time"},
            {"alu_wait", ratio(latency.alu_wait, n)},
            {"alu", ratio(latency.alu, n)},
            {"l0_wait", ratio(latency.l0_wait, n)},
            {"memory",
             {{"l0", at(MemoryLevel::kL0)},
              {"l1", at(MemoryLevel::kL1)},
              {"l2", at(MemoryLevel::kL2)},
              {"infinity_cache", at(MemoryLevel::kInfinityCache)},
              {"dram", at(MemoryLevel::kDram)}}},
            {"ra_wait", ratio(latency.ra_wait, n)},
            {"ra", ratio(latency.ra, n)},
            {"total", ratio(latency.total(), n)}};
}

}  // namespace

uint64_t LatencyBreakdown::total() const {
    uint64_t sum = alu_wait + alu + l0_wait + ra_wait + ra;
    for (uint64_t cycles : memory) sum += cycles;
    return sum;
}

double TimingReport::cycles_per_ray() const {
    return ratio(total_cycles, rays);
}

double TimingReport::time_seconds() const {
    return static_cast<double>(total_cycles) / (config.clock_ghz * 1.0e9);
}

uint64_t TimingReport::ra_idle_cycles() const {
    return gpu.compute_units * total_cycles - ra_busy_cycles;
}

double TimingReport::ra_utilisation() const {
    return ratio(ra_busy_cycles, gpu.compute_units * total_cycles);
}

uint64_t TimingReport::wave_slots() const {
    return gpu.compute_units * config.waves_per_cu;
}

Regime TimingReport::regime() const {
    Regime out;
    out.waves_per_slot = ratio(waves, wave_slots());
    // The balanced total: every slot busy for the same share of the summed wave lifetimes.
    const double balanced = static_cast<double>(wave_cycles) / static_cast<double>(wave_slots());
    out.total_over_balanced = balanced > 0.0 ? static_cast<double>(total_cycles) / balanced : 0.0;
    out.ra_utilisation = ra_utilisation();
    const uint64_t dram_bytes = level(*this, MemoryLevel::kDram).hits * config.line_bytes;
    out.dram_bytes_per_cycle = ratio(dram_bytes, total_cycles);
    out.infinity_cache_hit_rate = level(*this, MemoryLevel::kInfinityCache).hit_rate();
    // Peak DRAM bytes per core clock of the modeled (scaled) machine; 0 = unlimited.
    const double peak = gpu.dram_bandwidth_gb_per_s / config.clock_ghz;
    if (peak > 0.0 && out.dram_bytes_per_cycle >= Regime::kBoundFraction * peak) {
        out.bound = "memory";
    } else if (out.ra_utilisation >= Regime::kBoundFraction) {
        out.bound = "ray accelerator";
    }
    return out;
}

void TimingReport::add(const TimingReport& other) {
    lod = lod || other.lod;
    rays += other.rays;
    waves += other.waves;
    dispatches += other.dispatches;
    total_cycles += other.total_cycles;
    wave_cycles += other.wave_cycles;
    lane_instructions += other.lane_instructions;
    wave_instructions += other.wave_instructions;
    box_instructions += other.box_instructions;
    triangle_instructions += other.triangle_instructions;
    user_instructions += other.user_instructions;
    node_fetches += other.node_fetches;
    node_bytes += other.node_bytes;
    range_reads += other.range_reads;
    unique_lines += other.unique_lines;
    ra_busy_cycles += other.ra_busy_cycles;
    for (int i = 0; i < kMemoryLevels; ++i) {
        cache[i].hits += other.cache[i].hits;
        cache[i].merged += other.cache[i].merged;
        cache[i].misses += other.cache[i].misses;
    }
    latency.alu_wait += other.latency.alu_wait;
    latency.alu += other.latency.alu;
    latency.l0_wait += other.latency.l0_wait;
    for (int i = 0; i < kMemoryLevels; ++i) latency.memory[i] += other.latency.memory[i];
    latency.ra_wait += other.latency.ra_wait;
    latency.ra += other.latency.ra;
}

json regime_json(const Regime& regime) {
    return {{"waves_per_slot", regime.waves_per_slot},
            {"total_over_balanced", regime.total_over_balanced},
            {"ra_utilisation", regime.ra_utilisation},
            {"dram_bytes_per_cycle", regime.dram_bytes_per_cycle},
            {"infinity_cache_hit_rate", regime.infinity_cache_hit_rate},
            {"bound", regime.bound}};
}

double TimingReport::simt_efficiency() const {
    return ratio(lane_instructions, wave_instructions * kWaveSize);
}

json TimingReport::to_json() const {
    return {{"lod", lod},
            {"rays", rays},
            {"waves", waves},
            {"cycles",
             {{"total", total_cycles},
              {"per_ray", cycles_per_ray()},
              {"mean_wave", ratio(wave_cycles, waves)}}},
            {"time_seconds", time_seconds()},
            {"ra",
             {{"busy_cycles", ra_busy_cycles},
              {"idle_cycles", ra_idle_cycles()},
              {"utilisation", ra_utilisation()}}},
            {"cache", cache_json(*this)},
            {"fetches",
             {{"nodes", node_fetches},
              {"node_bytes", node_bytes},
              {"lines", level(*this, MemoryLevel::kL0).accesses()},
              {"ranges", range_reads}}},
            {"simt_efficiency", simt_efficiency()},
            {"instructions",
             {{"lane", lane_instructions},
              {"wave", wave_instructions},
              {"box", box_instructions},
              {"triangle", triangle_instructions},
              {"user", user_instructions}}},
            {"latency", latency_json(*this)},
            {"regime", regime_json(regime())},
            {"dispatches", dispatches},
            {"gpu",
             {{"scale", gpu.scale},
              {"compute_units", gpu.compute_units},
              {"shader_arrays", gpu.shader_arrays},
              {"wave_slots", wave_slots()},
              {"dram_bandwidth_gb_per_s", gpu.dram_bandwidth_gb_per_s}}},
            {"config", config.to_json()}};
}

json compare_reports(const TimingReport& baseline, const TimingReport& lod) {
    const auto lines = [](const TimingReport& r) { return level(r, MemoryLevel::kL0).accesses(); };
    const auto dram = [](const TimingReport& r) { return level(r, MemoryLevel::kDram).hits; };
    json time = baseline.total_cycles == 0 ? json(nullptr)
                                           : json(lod.time_seconds() / baseline.time_seconds());
    const json exact = baseline.to_json();
    return {{"baseline", exact},
            {"exact", exact},
            {"lod", lod.to_json()},
            {"relative",
             {{"cycles", relative(lod.total_cycles, baseline.total_cycles)},
              {"time_seconds", time},
              {"lane_instructions", relative(lod.lane_instructions, baseline.lane_instructions)},
              {"node_fetches", relative(lod.node_fetches, baseline.node_fetches)},
              {"node_bytes", relative(lod.node_bytes, baseline.node_bytes)},
              {"line_fetches", relative(lines(lod), lines(baseline))},
              {"dram_accesses", relative(dram(lod), dram(baseline))}}}};
}

}  // namespace bvhsim::timing
