// Set-associative LRU caches and the fetch path through them (cache_hierarchy.h).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <vector>

#include "bvhsim/timing/cache_hierarchy.h"
#include "cache_access.h"

namespace bvhsim::timing {
namespace {

// Cycles per line at the configured bandwidth, in fixed point; 0 = unlimited.
uint64_t dram_interval_fixed_point(const TimingConfig& config) {
    if (config.dram_bandwidth_gb_per_s <= 0.0) return 0;
    const double cycles_per_line =
        config.clock_ghz * static_cast<double>(config.line_bytes) / config.dram_bandwidth_gb_per_s;
    return std::max<uint64_t>(
        1,
        static_cast<uint64_t>(std::llround(std::ldexp(cycles_per_line, detail::kFixedPointBits))));
}

}  // namespace

double CacheLevelStats::hit_rate() const {
    const uint64_t total = accesses();
    return total == 0 ? 0.0 : static_cast<double>(hits + merged) / static_cast<double>(total);
}

SetAssociativeCache::SetAssociativeCache(const CacheLevelConfig& config, uint64_t line_bytes)
    : m_ways(static_cast<uint32_t>(config.ways)),
      m_set_mask(static_cast<uint32_t>(config.size_bytes / (line_bytes * config.ways) - 1)),
      m_age_offset(set_layout(m_ways).age_offset),
      m_ready_offset(set_layout(m_ways).ready_offset),
      m_set_stride(set_layout(m_ways).stride),
      m_latency(config.latency_cycles),
      m_sets((static_cast<size_t>(m_set_mask) + 1) * m_set_stride) {
    m_initial_ages.fill(detail::kPaddingAge);
    for (uint32_t way = 0; way < m_ways; ++way) m_initial_ages[way] = static_cast<uint8_t>(way);
}

// Empty ways start with distinct ages, so that the LRU order is always a permutation.
void SetAssociativeCache::initialise_ages(uint8_t* ages) const {
    std::memcpy(ages, m_initial_ages.data(), m_ready_offset - m_age_offset);
}

bool SetAssociativeCache::find(uint32_t line, uint64_t& ready) {
    return find_in(set_bytes(line), line, ready);
}

void SetAssociativeCache::insert(uint32_t line, uint64_t ready) {
    insert_in(set_bytes(line), line, ready);
}

CacheHierarchy::CacheHierarchy(const TimingConfig& config)
    : m_cus_per_array(config.cus_per_shader_array),
      m_dram_latency(config.dram_latency_cycles),
      m_dram_interval_fp(dram_interval_fixed_point(config)) {
    config.validate();
    const uint64_t arrays = (config.compute_units + m_cus_per_array - 1) / m_cus_per_array;
    m_l0.assign(config.compute_units, SetAssociativeCache(config.l0, config.line_bytes));
    m_l1.assign(arrays, SetAssociativeCache(config.l1, config.line_bytes));
    m_shared.emplace_back(config.l2, config.line_bytes);
    if (config.infinity_cache_enabled) {
        m_shared.emplace_back(config.infinity_cache, config.line_bytes);
    }
    m_depth = 2 + static_cast<int>(m_shared.size());
    link_paths();
}

CacheHierarchy::CacheHierarchy(const CacheHierarchy& other)
    : m_l0(other.m_l0),
      m_l1(other.m_l1),
      m_shared(other.m_shared),
      m_depth(other.m_depth),
      m_cus_per_array(other.m_cus_per_array),
      m_dram_latency(other.m_dram_latency),
      m_dram_interval_fp(other.m_dram_interval_fp),
      m_dram_free_fp(other.m_dram_free_fp) {
    std::copy(std::begin(other.m_stats), std::end(other.m_stats), std::begin(m_stats));
    link_paths();
}

CacheHierarchy& CacheHierarchy::operator=(const CacheHierarchy& other) {
    if (this != &other) {
        CacheHierarchy copy(other);
        m_l0 = std::move(copy.m_l0);
        m_l1 = std::move(copy.m_l1);
        m_shared = std::move(copy.m_shared);
        m_depth = copy.m_depth;
        m_cus_per_array = copy.m_cus_per_array;
        m_dram_latency = copy.m_dram_latency;
        m_dram_interval_fp = copy.m_dram_interval_fp;
        m_dram_free_fp = copy.m_dram_free_fp;
        std::copy(std::begin(copy.m_stats), std::end(copy.m_stats), std::begin(m_stats));
        link_paths();
    }
    return *this;
}

// Each CU's path: its L0, its shader array's GL1, then the shared levels.
void CacheHierarchy::link_paths() {
    m_paths.assign(m_l0.size() * kCacheLevels, nullptr);
    for (uint64_t cu = 0; cu < m_l0.size(); ++cu) {
        SetAssociativeCache** path = &m_paths[cu * kCacheLevels];
        path[0] = &m_l0[cu];
        path[1] = &m_l1[cu / m_cus_per_array];
        for (size_t shared = 0; shared < m_shared.size(); ++shared) {
            path[2 + shared] = &m_shared[shared];
        }
    }
}

bool CacheHierarchy::all_ways(uint32_t l0_ways, uint32_t outer_ways) const {
    auto has = [](const std::vector<SetAssociativeCache>& caches, uint32_t ways) {
        return std::all_of(caches.begin(), caches.end(), [ways](const SetAssociativeCache& cache) {
            return cache.m_ways == ways;
        });
    };
    return has(m_l0, l0_ways) && has(m_l1, outer_ways) && has(m_shared, outer_ways);
}

LineAccess CacheHierarchy::access(uint64_t cu, uint32_t line, uint64_t cycle) {
    return access_inline(cu, line, cycle);
}

void CacheHierarchy::warm_shared(uint32_t line, uint64_t cycle) {
    size_t level = 0;
    for (uint64_t ready = 0; level < m_shared.size(); ++level)
        if (m_shared[level].find(line, ready)) break;
    for (size_t filled = 0; filled < level; ++filled) m_shared[filled].insert(line, cycle);
}

}  // namespace bvhsim::timing
