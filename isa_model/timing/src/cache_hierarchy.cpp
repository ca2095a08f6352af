// Set-associative LRU caches and the fetch path through them (cache_hierarchy.h).
#include <algorithm>
#include <cmath>
#include <cstring>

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
    : m_ways(static_cast<uint32_t>(config.ways)),
      m_set_mask(static_cast<uint32_t>(config.size_bytes / (line_bytes * config.ways) - 1)),
      m_set_stride(3 * m_ways),
      m_latency(config.latency_cycles),
      m_words((static_cast<size_t>(m_set_mask) + 1) * m_set_stride, 0) {
    for (size_t set = 0; set <= m_set_mask; ++set) {
        std::fill_n(m_words.begin() + static_cast<std::ptrdiff_t>(set * m_set_stride), m_ways,
                    kEmpty);
    }
}

namespace {
uint64_t load_ready(const uint32_t* words) {
    uint64_t ready;
    std::memcpy(&ready, words, sizeof ready);
    return ready;
}
void store_ready(uint32_t* words, uint64_t ready) {
    std::memcpy(words, &ready, sizeof ready);
}
// Ways [0, count) move to [1, count]: a short loop beats a call to memmove for <= 64 ways.
void shift_down(uint32_t* lines, uint32_t* ready, uint32_t count) {
    for (uint32_t way = count; way > 0; --way) {
        lines[way] = lines[way - 1];
        ready[2 * way] = ready[2 * way - 2];
        ready[2 * way + 1] = ready[2 * way - 1];
    }
}
}  // namespace

// Ways sit most recently used first, so LRU is the order itself: a hit moves its way to the
// front, a fill shifts every way down and drops the last.
bool SetAssociativeCache::find(uint32_t line, uint64_t& found_ready) {
    uint32_t* lines = set_words(line);
    uint32_t way = 0;
    while (way < m_ways && lines[way] != line) ++way;
    if (way == m_ways) return false;
    uint32_t* ready = lines + m_ways;
    found_ready = load_ready(ready + 2 * way);
    shift_down(lines, ready, way);
    lines[0] = line;
    store_ready(ready, found_ready);
    return true;
}

void SetAssociativeCache::insert(uint32_t line, uint64_t ready_cycle) {
    uint32_t* lines = set_words(line);
    uint32_t* ready = lines + m_ways;
    shift_down(lines, ready, m_ways - 1);
    lines[0] = line;
    store_ready(ready, ready_cycle);
}

CacheHierarchy::CacheHierarchy(const TimingConfig& config)
    : m_dram_latency(config.dram_latency_cycles),
      m_dram_interval_fp(dram_interval_fixed_point(config)) {
    config.validate();
    const uint64_t per_array = config.cus_per_shader_array;
    const uint64_t arrays = (config.compute_units + per_array - 1) / per_array;
    m_l0.assign(config.compute_units, SetAssociativeCache(config.l0, config.line_bytes));
    m_l1.assign(arrays, SetAssociativeCache(config.l1, config.line_bytes));
    m_shared.emplace_back(config.l2, config.line_bytes);
    if (config.infinity_cache_enabled) {
        m_shared.emplace_back(config.infinity_cache, config.line_bytes);
    }
    m_depth = 2 + static_cast<int>(m_shared.size());
    m_paths.assign(config.compute_units * kCacheLevels, nullptr);
    for (uint64_t cu = 0; cu < config.compute_units; ++cu) {
        SetAssociativeCache** path = &m_paths[cu * kCacheLevels];
        path[0] = &m_l0[cu];
        path[1] = &m_l1[cu / per_array];
        for (size_t shared = 0; shared < m_shared.size(); ++shared) {
            path[2 + shared] = &m_shared[shared];
        }
    }
}

uint64_t CacheHierarchy::dram_start(uint64_t cycle) {
    if (m_dram_interval_fp == 0) return cycle;
    const uint64_t start_fp = std::max(cycle << kFixedPointBits, m_dram_free_fp);
    m_dram_free_fp = start_fp + m_dram_interval_fp;
    // The request starts on the first whole cycle at or after its slot.
    return (start_fp + (1ull << kFixedPointBits) - 1) >> kFixedPointBits;
}

void CacheHierarchy::prefetch(uint64_t cu, uint32_t line) const {
    SetAssociativeCache* const* path = &m_paths[cu * kCacheLevels];
    for (int level = 0; level < m_depth; ++level) path[level]->prefetch(line);
}

LineAccess CacheHierarchy::access(uint64_t cu, uint32_t line, uint64_t cycle) {
    SetAssociativeCache* const* path = &m_paths[cu * kCacheLevels];
    LineAccess result;
    int level = 0;
    for (; level < m_depth; ++level) {
        uint64_t ready = 0;
        if (!path[level]->find(line, ready)) {
            ++m_stats[level].misses;
            continue;
        }
        const uint64_t served = cycle + path[level]->latency();
        ++(ready > served ? m_stats[level].merged : m_stats[level].hits);
        result.data_ready = std::max(ready, served);
        break;
    }
    if (level == m_depth) {
        ++m_stats[static_cast<int>(MemoryLevel::kDram)].hits;
        result.data_ready = dram_start(cycle) + m_dram_latency;
    }
    // Without the Infinity Cache, DRAM is still reported as MemoryLevel::kDram.
    result.level = level == m_depth ? MemoryLevel::kDram : static_cast<MemoryLevel>(level);
    // Every level that missed now holds the line, usable once its data has arrived.
    for (int filled = 0; filled < level; ++filled) path[filled]->insert(line, result.data_ready);
    return result;
}

}  // namespace bvhsim::timing
