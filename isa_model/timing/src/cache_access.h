// The line lookups of the timing model's caches (cache_hierarchy.h), inline: the simulator's
// fetch loop (simulate.cpp) and CacheHierarchy::access run them without a call per line and per
// level. Private to the library.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "bvhsim/timing/cache_hierarchy.h"

namespace bvhsim::timing {
namespace detail {

constexpr int kFixedPointBits = 16;  // DRAM bandwidth accounting in 1/65536 cycle

constexpr uint8_t kPaddingAge = 127;  // above every real age (ways <= 64)

// A way's tag: the complement of its line, so that an empty way (and padding) is zero bytes and
// matches only line 0xFFFFFFFF, which the contract rules out.
inline uint32_t stored_tag(uint32_t line) {
    return ~line;
}

#if defined(__SSE2__)
// Bit w set when way w holds `line`, over `blocks` blocks of four ways. All blocks are compared
// before one test, which keeps the loop free of data-dependent branches.
template <uint32_t kFixedBlocks>
[[gnu::always_inline]] inline uint64_t tag_matches(const uint8_t* tags, uint32_t blocks,
                                                   uint32_t tag) {
    if constexpr (kFixedBlocks != 0) blocks = kFixedBlocks;  // unrolled for common ways
    const __m128i key = _mm_set1_epi32(static_cast<int>(tag));
    uint64_t matches = 0;
    for (uint32_t block = 0; block < blocks; ++block) {
        const __m128i ways4 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(tags + 16 * block));
        const int match = _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(ways4, key)));
        matches |= static_cast<uint64_t>(match) << (4 * block);
    }
    return matches;
}
#endif

// The way whose tag is `tag`, or `ways` when none is (a line sits in at most one way).
[[gnu::always_inline]] inline uint32_t find_way(const uint8_t* tags, uint32_t ways, uint32_t tag) {
#if defined(__SSE2__)
    const uint32_t blocks = (ways + 3) / 4;
    uint64_t matches = 0;
    switch (blocks) {
        case 1:
            matches = tag_matches<1>(tags, blocks, tag);
            break;
        case 2:
            matches = tag_matches<2>(tags, blocks, tag);
            break;
        case 4:
            matches = tag_matches<4>(tags, blocks, tag);
            break;
        default:
            matches = tag_matches<0>(tags, blocks, tag);
            break;
    }
    if (matches != 0) return static_cast<uint32_t>(std::countr_zero(matches));
#else
    for (uint32_t way = 0; way < ways; ++way) {
        uint32_t stored;
        std::memcpy(&stored, tags + 4 * way, sizeof stored);
        if (stored == tag) return way;
    }
#endif
    return ways;
}

// Makes `way` the most recently used: every way younger than it ages by one.
[[gnu::always_inline]] inline void touch(uint8_t* ages, uint32_t ways, uint32_t way) {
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
[[gnu::always_inline]] inline uint32_t oldest_way(const uint8_t* ages, uint32_t ways) {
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

// Whether a set's ages are still the zero bytes of a new cache (before the set's first insert).
[[gnu::always_inline]] inline bool ages_unset(const uint8_t* ages) {
#if defined(__SSE2__)
    const __m128i block = _mm_loadu_si128(reinterpret_cast<const __m128i*>(ages));
    return _mm_movemask_epi8(_mm_cmpeq_epi8(block, _mm_setzero_si128())) == 0xFFFF;
#else
    for (int i = 0; i < 16; ++i)
        if (ages[i] != 0) return false;
    return true;
#endif
}

#if defined(__SSE2__)
// touch() for a set of at most 16 ways, whose ages are one 16 B block: one load and one store (a
// byte store after the block's would stall the next load of the block, which spans both).
[[gnu::always_inline]] inline void touch_block(uint8_t* ages, uint32_t way) {
    auto* block = reinterpret_cast<__m128i*>(ages);
    const __m128i current = _mm_loadu_si128(block);
    const __m128i age = _mm_set1_epi8(static_cast<char>(ages[way]));
    // The ages are distinct and the padding (127) is above them: only `way` equals its age.
    const __m128i aged = _mm_sub_epi8(current, _mm_cmplt_epi8(current, age));
    _mm_storeu_si128(block, _mm_andnot_si128(_mm_cmpeq_epi8(current, age), aged));
}
#endif

}  // namespace detail

template <uint32_t kWays>
[[gnu::always_inline]] inline bool SetAssociativeCache::find_in(uint8_t* set, uint32_t line,
                                                                uint64_t& ready) {
    const uint32_t ways = kWays != 0 ? kWays : m_ways;
    const SetLayout layout =
        kWays != 0 ? set_layout(kWays) : SetLayout{m_age_offset, m_ready_offset, m_set_stride};
    const uint32_t way = detail::find_way(set, ways, detail::stored_tag(line));
    if (way == ways) return false;
#if defined(__SSE2__)
    if (ways <= 16) {
        detail::touch_block(set + layout.age_offset, way);
    } else {
        detail::touch(set + layout.age_offset, ways, way);
    }
#else
    detail::touch(set + layout.age_offset, ways, way);
#endif
    std::memcpy(&ready, set + layout.ready_offset + 8 * way, sizeof ready);
    return true;
}

template <uint32_t kWays>
[[gnu::always_inline]] inline void SetAssociativeCache::insert_in(uint8_t* set, uint32_t line,
                                                                  uint64_t ready) {
    const uint32_t ways = kWays != 0 ? kWays : m_ways;
    const SetLayout layout =
        kWays != 0 ? set_layout(kWays) : SetLayout{m_age_offset, m_ready_offset, m_set_stride};
    uint8_t* ages = set + layout.age_offset;
    const uint32_t victim = ways <= 16 ? replace_oldest_block(ages) : replace_oldest(ages);
    const uint32_t tag = detail::stored_tag(line);
    std::memcpy(set + 4 * victim, &tag, sizeof tag);
    std::memcpy(set + layout.ready_offset + 8 * victim, &ready, sizeof ready);
}

// The least recently used way, made the most recently used (any number of ways).
inline uint32_t SetAssociativeCache::replace_oldest(uint8_t* ages) const {
    if (detail::ages_unset(ages)) [[unlikely]]
        initialise_ages(ages);
    const uint32_t victim = detail::oldest_way(ages, m_ways);
    detail::touch(ages, m_ways, victim);
    return victim;
}

// replace_oldest() for at most 16 ways (one block of ages): the victim is the one way of age
// ways - 1; every other way is younger and ages by one (the padding, 127, is not younger). A
// set's first insert finds no such way in the zero bytes of a new cache and writes the initial
// ages first (with one way, zero ages are already valid).
[[gnu::always_inline]] inline uint32_t SetAssociativeCache::replace_oldest_block(
    uint8_t* ages) const {
#if defined(__SSE2__)
    auto* block = reinterpret_cast<__m128i*>(ages);
    const __m128i oldest = _mm_set1_epi8(static_cast<char>(m_ways - 1));
    __m128i current = _mm_loadu_si128(block);
    __m128i is_oldest = _mm_cmpeq_epi8(current, oldest);
    auto mask = static_cast<uint32_t>(_mm_movemask_epi8(is_oldest));
    if (mask == 0) [[unlikely]] {
        initialise_ages(ages);
        current = _mm_loadu_si128(block);
        is_oldest = _mm_cmpeq_epi8(current, oldest);
        mask = static_cast<uint32_t>(_mm_movemask_epi8(is_oldest));
    }
    const __m128i aged = _mm_sub_epi8(current, _mm_cmplt_epi8(current, oldest));
    _mm_storeu_si128(block, _mm_andnot_si128(is_oldest, aged));
    return static_cast<uint32_t>(std::countr_zero(mask));
#else
    return replace_oldest(ages);
#endif
}

inline uint64_t CacheHierarchy::dram_start(uint64_t cycle) {
    if (m_dram_interval_fp == 0) return cycle;
    const uint64_t start_fp = std::max(cycle << detail::kFixedPointBits, m_dram_free_fp);
    m_dram_free_fp = start_fp + m_dram_interval_fp;
    // The request starts on the first whole cycle at or after its slot.
    return (start_fp + (1ull << detail::kFixedPointBits) - 1) >> detail::kFixedPointBits;
}

// One level's lookup: on a hit, when its data is at the CU; on a miss, the level's count.
template <uint32_t kWays>
[[gnu::always_inline]] inline bool CacheHierarchy::look_up(SetAssociativeCache& cache, int level,
                                                           uint32_t line, uint64_t cycle,
                                                           uint8_t*& set, LineAccess& result) {
    set = cache.set_bytes<kWays>(line);
    uint64_t ready = 0;
    if (!cache.find_in<kWays>(set, line, ready)) {
        ++m_stats[level].misses;
        return false;
    }
    const uint64_t served = cycle + cache.latency();
    ++(ready > served ? m_stats[level].merged : m_stats[level].hits);
    result.data_ready = std::max(ready, served);
    return true;
}

template <uint32_t kL0Ways, uint32_t kOuterWays>
[[gnu::always_inline]] inline LineAccess CacheHierarchy::access_inline(uint64_t cu, uint32_t line,
                                                                       uint64_t cycle) {
    SetAssociativeCache* const* path = &m_paths[cu * kCacheLevels];
    uint8_t* sets[kCacheLevels];  // the line's set in each level looked up
    LineAccess result;
    int level = 0;
    if (!look_up<kL0Ways>(*path[0], 0, line, cycle, sets[0], result)) {
        for (level = 1; level < m_depth; ++level)
            if (look_up<kOuterWays>(*path[level], level, line, cycle, sets[level], result)) break;
    }
    if (level == m_depth) {
        ++m_stats[static_cast<int>(MemoryLevel::kDram)].hits;
        result.data_ready = dram_start(cycle) + m_dram_latency;
    }
    // Without the Infinity Cache, DRAM is still reported as MemoryLevel::kDram.
    result.level = level == m_depth ? MemoryLevel::kDram : static_cast<MemoryLevel>(level);
    // Every level that missed now holds the line, usable once its data has arrived.
    if (level > 0) path[0]->insert_in<kL0Ways>(sets[0], line, result.data_ready);
    for (int filled = 1; filled < level; ++filled)
        path[filled]->insert_in<kOuterWays>(sets[filled], line, result.data_ready);
    return result;
}

[[gnu::always_inline]] inline void CacheHierarchy::prefetch_shared_sets(uint32_t line) const {
    for (const SetAssociativeCache& cache : m_shared) {
        const uint8_t* set = cache.set_bytes(line);
        __builtin_prefetch(set);       // tags
        __builtin_prefetch(set + 64);  // ages and the first ready cycles (up to 16 ways)
    }
}

}  // namespace bvhsim::timing
