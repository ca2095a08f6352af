// Set-associative LRU caches and the fetch path through them (cache_hierarchy.h).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <vector>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "bvhsim/timing/cache_hierarchy.h"

namespace bvhsim::timing {
namespace {

constexpr int kFixedPointBits = 16;  // DRAM bandwidth accounting in 1/65536 cycle

// Cycles per line at the configured bandwidth, in fixed point; 0 = unlimited.
uint64_t dram_interval_fixed_point(const TimingConfig& config) {
    if (config.dram_bandwidth_gb_per_s <= 0.0) return 0;
    const double cycles_per_line =
        config.clock_ghz * static_cast<double>(config.line_bytes) / config.dram_bandwidth_gb_per_s;
    return std::max<uint64_t>(
        1, static_cast<uint64_t>(std::llround(std::ldexp(cycles_per_line, kFixedPointBits))));
}

}  // namespace

double CacheLevelStats::hit_rate() const {
    const uint64_t total = accesses();
    return total == 0 ? 0.0 : static_cast<double>(hits + merged) / static_cast<double>(total);
}

namespace {

constexpr uint32_t kNoLine = ~0u;     // tag of an empty way and of padding (lines are smaller)
constexpr uint8_t kPaddingAge = 127;  // above every real age (ways <= 64)

uint32_t round_up_16(uint32_t bytes) {
    return (bytes + 15) / 16 * 16;
}

#if defined(__SSE2__)
// Bit w set when way w holds `line`, over `blocks` blocks of four ways. All blocks are compared
// before one test, which keeps the loop free of data-dependent branches.
template <uint32_t kFixedBlocks>
uint64_t tag_matches(const uint8_t* tags, uint32_t blocks, uint32_t line) {
    if constexpr (kFixedBlocks != 0) blocks = kFixedBlocks;  // unrolled for common ways
    const __m128i key = _mm_set1_epi32(static_cast<int>(line));
    uint64_t matches = 0;
    for (uint32_t block = 0; block < blocks; ++block) {
        const __m128i ways4 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(tags + 16 * block));
        const int match = _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(ways4, key)));
        matches |= static_cast<uint64_t>(match) << (4 * block);
    }
    return matches;
}
#endif

// The way holding `line`, or `ways` when none does (a line sits in at most one way).
uint32_t find_way(const uint8_t* tags, uint32_t ways, uint32_t line) {
#if defined(__SSE2__)
    const uint32_t blocks = (ways + 3) / 4;
    uint64_t matches = 0;
    switch (blocks) {
        case 1:
            matches = tag_matches<1>(tags, blocks, line);
            break;
        case 2:
            matches = tag_matches<2>(tags, blocks, line);
            break;
        case 4:
            matches = tag_matches<4>(tags, blocks, line);
            break;
        default:
            matches = tag_matches<0>(tags, blocks, line);
            break;
    }
    if (matches != 0) return static_cast<uint32_t>(std::countr_zero(matches));
#else
    for (uint32_t way = 0; way < ways; ++way) {
        uint32_t tag;
        std::memcpy(&tag, tags + 4 * way, sizeof tag);
        if (tag == line) return way;
    }
#endif
    return ways;
}

// Makes `way` the most recently used: every way younger than it ages by one.
void touch(uint8_t* ages, uint32_t ways, uint32_t way) {
    const uint8_t age = ages[way];
#if defined(__SSE2__)
    const __m128i threshold = _mm_set1_epi8(static_cast<char>(age));
    for (uint32_t first = 0; first < ways; first += 16) {
        auto* block = reinterpret_cast<__m128i*>(ages + first);
        const __m128i current = _mm_loadu_si128(block);
        // younger = 0xFF where current < age; subtracting it adds one.
        const __m128i younger = _mm_cmplt_epi8(current, threshold);
        _mm_storeu_si128(block, _mm_sub_epi8(current, younger));
    }
#else
    for (uint32_t other = 0; other < ways; ++other) ages[other] += ages[other] < age ? 1 : 0;
#endif
    ages[way] = 0;
}

// The least recently used way: the one whose age is ways - 1.
uint32_t oldest_way(const uint8_t* ages, uint32_t ways) {
#if defined(__SSE2__)
    const __m128i oldest = _mm_set1_epi8(static_cast<char>(ways - 1));
    uint64_t matches = 0;
    for (uint32_t first = 0; first < ways; first += 16) {
        const __m128i block = _mm_loadu_si128(reinterpret_cast<const __m128i*>(ages + first));
        matches |= static_cast<uint64_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(block, oldest))) << first;
    }
    if (matches != 0) return static_cast<uint32_t>(std::countr_zero(matches));
#else
    for (uint32_t way = 0; way < ways; ++way) {
        if (ages[way] == ways - 1) return way;
    }
#endif
    return 0;  // unreachable: the ages are a permutation of 0 .. ways - 1
}

}  // namespace

SetAssociativeCache::SetAssociativeCache(const CacheLevelConfig& config, uint64_t line_bytes)
    : m_ways(static_cast<uint32_t>(config.ways)),
      m_set_mask(static_cast<uint32_t>(config.size_bytes / (line_bytes * config.ways) - 1)),
      m_age_offset(round_up_16(4 * m_ways)),
      m_ready_offset(m_age_offset + round_up_16(m_ways)),
      m_set_stride((m_ready_offset + 8 * m_ways + 63) / 64 * 64),
      m_latency(config.latency_cycles),
      m_lines((static_cast<size_t>(m_set_mask) + 1) * m_set_stride / 64, HostLine{}) {
    for (size_t set = 0; set <= m_set_mask; ++set) {
        uint8_t* block = m_lines.data()->bytes + set * m_set_stride;
        std::memset(block, 0xFF, m_age_offset);  // every tag kNoLine
        std::memset(block + m_age_offset, kPaddingAge, m_ready_offset - m_age_offset);
        // Empty ways start with distinct ages, so that the LRU order is always a permutation.
        for (uint32_t way = 0; way < m_ways; ++way) block[m_age_offset + way] = uint8_t(way);
    }
    static_assert(kNoLine == 0xFFFFFFFFu);
}

bool SetAssociativeCache::find(uint32_t line, uint64_t& ready) {
    uint8_t* set = set_bytes(line);
    const uint32_t way = find_way(set, m_ways, line);
    if (way == m_ways) return false;
    touch(set + m_age_offset, m_ways, way);
    std::memcpy(&ready, set + m_ready_offset + 8 * way, sizeof ready);
    return true;
}

void SetAssociativeCache::insert(uint32_t line, uint64_t ready) {
    uint8_t* set = set_bytes(line);
    const uint32_t victim = oldest_way(set + m_age_offset, m_ways);
    touch(set + m_age_offset, m_ways, victim);
    std::memcpy(set + 4 * victim, &line, sizeof line);
    std::memcpy(set + m_ready_offset + 8 * victim, &ready, sizeof ready);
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

uint64_t CacheHierarchy::dram_start(uint64_t cycle) {
    if (m_dram_interval_fp == 0) return cycle;
    const uint64_t start_fp = std::max(cycle << kFixedPointBits, m_dram_free_fp);
    m_dram_free_fp = start_fp + m_dram_interval_fp;
    // The request starts on the first whole cycle at or after its slot.
    return (start_fp + (1ull << kFixedPointBits) - 1) >> kFixedPointBits;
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

void CacheHierarchy::warm_shared(uint32_t line, uint64_t cycle) {
    size_t level = 0;
    for (uint64_t ready = 0; level < m_shared.size(); ++level)
        if (m_shared[level].find(line, ready)) break;
    for (size_t filled = 0; filled < level; ++filled) m_shared[filled].insert(line, cycle);
}

}  // namespace bvhsim::timing
