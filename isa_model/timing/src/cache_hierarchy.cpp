// Set-associative LRU caches and the fetch path through them (cache_hierarchy.h).
#include <algorithm>
#include <cmath>

#include "bvhsim/timing/cache_hierarchy.h"

namespace bvhsim::timing {
namespace {

constexpr int kFixedPointBits = 16;  // DRAM bandwidth accounting in 1/65536 cycle

// Cycles per line at the configured bandwidth, in fixed point; 0 = unlimited.
uint64_t dram_interval_fixed_point(const TimingConfig& config) {
    if (config.dram_bandwidth_gb_per_s <= 0.0) return 0;
    const double cycles_per_line = config.clock_ghz * static_cast<double>(config.line_bytes) /
                                   config.dram_bandwidth_gb_per_s;
    return std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(
                                     std::ldexp(cycles_per_line, kFixedPointBits))));
}

}  // namespace

double CacheLevelStats::hit_rate() const {
    const uint64_t total = accesses();
    return total == 0 ? 0.0 : static_cast<double>(hits + merged) / static_cast<double>(total);
}

SetAssociativeCache::SetAssociativeCache(const CacheLevelConfig& config, uint64_t line_bytes)
    : m_ways(config.ways),
      m_set_mask(config.size_bytes / (line_bytes * config.ways) - 1),
      m_latency(config.latency_cycles),
      m_lines(config.size_bytes / line_bytes, kEmpty),
      m_ready(config.size_bytes / line_bytes, 0) {}

uint64_t* SetAssociativeCache::find(uint64_t line) {
    const uint64_t base = (line & m_set_mask) * m_ways;
    uint64_t* lines = m_lines.data() + base;
    uint64_t* ready = m_ready.data() + base;
    for (uint64_t way = 0; way < m_ways; ++way) {
        if (lines[way] != line) continue;
        // Move to front: ways [0, way) shift down by one.
        const uint64_t found_ready = ready[way];
        std::copy_backward(lines, lines + way, lines + way + 1);
        std::copy_backward(ready, ready + way, ready + way + 1);
        lines[0] = line;
        ready[0] = found_ready;
        return ready;
    }
    return nullptr;
}

void SetAssociativeCache::insert(uint64_t line, uint64_t ready_cycle) {
    const uint64_t base = (line & m_set_mask) * m_ways;
    uint64_t* lines = m_lines.data() + base;
    uint64_t* ready = m_ready.data() + base;
    // The least recently used way (the last) falls out.
    std::copy_backward(lines, lines + m_ways - 1, lines + m_ways);
    std::copy_backward(ready, ready + m_ways - 1, ready + m_ways);
    lines[0] = line;
    ready[0] = ready_cycle;
}

CacheHierarchy::CacheHierarchy(const TimingConfig& config)
    : m_cus_per_shader_array(config.cus_per_shader_array),
      m_dram_latency(config.dram_latency_cycles),
      m_dram_interval_fp(dram_interval_fixed_point(config)) {
    config.validate();
    const uint64_t arrays =
        (config.compute_units + config.cus_per_shader_array - 1) / config.cus_per_shader_array;
    m_l0.assign(config.compute_units, SetAssociativeCache(config.l0, config.line_bytes));
    m_l1.assign(arrays, SetAssociativeCache(config.l1, config.line_bytes));
    m_shared.emplace_back(config.l2, config.line_bytes);
    if (config.infinity_cache_enabled) {
        m_shared.emplace_back(config.infinity_cache, config.line_bytes);
    }
}

uint64_t CacheHierarchy::dram_start(uint64_t cycle) {
    if (m_dram_interval_fp == 0) return cycle;
    const uint64_t start_fp = std::max(cycle << kFixedPointBits, m_dram_free_fp);
    m_dram_free_fp = start_fp + m_dram_interval_fp;
    // The request starts on the first whole cycle at or after its slot.
    return (start_fp + (1ull << kFixedPointBits) - 1) >> kFixedPointBits;
}

LineAccess CacheHierarchy::access(uint64_t cu, uint64_t line, uint64_t cycle) {
    SetAssociativeCache* path[kMemoryLevels - 1] = {&m_l0[cu], &m_l1[cu / m_cus_per_shader_array],
                                                    nullptr, nullptr};
    int depth = 2;
    for (SetAssociativeCache& shared : m_shared) path[depth++] = &shared;

    LineAccess result;
    int level = 0;
    for (; level < depth; ++level) {
        const uint64_t* ready = path[level]->find(line);
        if (ready == nullptr) {
            ++m_stats[level].misses;
            continue;
        }
        const uint64_t served = cycle + path[level]->latency();
        ++(*ready > served ? m_stats[level].merged : m_stats[level].hits);
        result.data_ready = std::max(*ready, served);
        break;
    }
    if (level == depth) {
        ++m_stats[static_cast<int>(MemoryLevel::kDram)].hits;
        result.data_ready = dram_start(cycle) + m_dram_latency;
    }
    // Without the Infinity Cache, DRAM is still reported as MemoryLevel::kDram.
    result.level = level == depth ? MemoryLevel::kDram : static_cast<MemoryLevel>(level);
    // Every level that missed now holds the line, usable once its data has arrived.
    for (int filled = 0; filled < level; ++filled) path[filled]->insert(line, result.data_ready);
    return result;
}

}  // namespace bvhsim::timing
