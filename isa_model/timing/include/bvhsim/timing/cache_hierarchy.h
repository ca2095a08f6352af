// The node-fetch path: L0 per CU, GL1 per shader array, L2, optional Infinity Cache, DRAM
// (isa_model/timing/README.md; sizes and latencies in timing_config.h). Public so that tests can
// probe its timing gates directly, as Ramulator's device_timings tests do.
//
// Contract: access() is called in (nearly) nondecreasing cycle order: the simulator's event
// loop issues in time order, and one instruction's lines run at most a few dozen cycles ahead. A
// line is allocated in every level it missed at the cycle of the request, with the cycle its data
// reaches the CU ("ready"); an access that finds a line still in flight (ready > cycle + that
// level's latency) is a *merge*: it waits for that fill (an MSHR hit) and sends no request further
// down. So an access one cycle before the data is ready is not served early: its data arrives at
// ready, never at cycle + latency < ready.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "bvhsim/timing/timing_config.h"
#include "bvhsim/timing/zeroed_host_buffer.h"

namespace bvhsim::timing {

/// Where a line access was served, nearest first.
enum class MemoryLevel : uint8_t { kL0 = 0, kL1, kL2, kInfinityCache, kDram };
inline constexpr int kMemoryLevels = 5;

/// Where a set's parts lie in its block (SetAssociativeCache::m_sets), for `ways` ways.
struct SetLayout {
    uint32_t age_offset;    // bytes from the set's start to its ages
    uint32_t ready_offset;  // bytes from the set's start to its ready cycles
    uint32_t stride;        // whole host lines
};
constexpr SetLayout set_layout(uint32_t ways) {
    const uint32_t age_offset = (4 * ways + 15) / 16 * 16;
    const uint32_t ready_offset = age_offset + (ways + 15) / 16 * 16;
    return {age_offset, ready_offset, (ready_offset + 8 * ways + 63) / 64 * 64};
}

/// One set-associative cache with true LRU, allocate on miss.
class SetAssociativeCache {
  public:
    SetAssociativeCache(const CacheLevelConfig& config, uint64_t line_bytes);

    /// Whether `line` is present; if so, makes it most recently used and sets `ready` to the
    /// cycle its data is (or will be) at the CU.
    bool find(uint32_t line, uint64_t& ready);
    /// Installs `line` (not present) with `ready` as most recently used, in place of the least
    /// recently used way (empty ways are the least recently used of all).
    void insert(uint32_t line, uint64_t ready);
    uint64_t latency() const { return m_latency; }

  private:
    friend class CacheHierarchy;  // its access() runs the sets' lookups without calls

    // The lookups take kWays, the cache's ways when the caller knows them at compile time (the
    // default geometry's), or 0 to read them from the cache.
    template <uint32_t kWays = 0>
    uint8_t* set_bytes(uint32_t line) {
        const uint32_t stride = kWays != 0 ? set_layout(kWays).stride : m_set_stride;
        return m_sets.data() + static_cast<size_t>(line & m_set_mask) * stride;
    }
    const uint8_t* set_bytes(uint32_t line) const {
        return m_sets.data() + static_cast<size_t>(line & m_set_mask) * m_set_stride;
    }
    template <uint32_t kWays = 0>
    bool find_in(uint8_t* set, uint32_t line, uint64_t& ready);
    template <uint32_t kWays = 0>
    void insert_in(uint8_t* set, uint32_t line, uint64_t ready);
    void initialise_ages(uint8_t* ages) const;
    uint32_t replace_oldest(uint8_t* ages) const;
    uint32_t replace_oldest_block(uint8_t* ages) const;

    uint32_t m_ways;
    uint32_t m_set_mask;
    uint32_t m_age_offset;    // bytes from the set's start to its ages
    uint32_t m_ready_offset;  // bytes from the set's start to its ready cycles
    uint32_t m_set_stride;    // whole host lines
    uint64_t m_latency;
    // A set's ages before its first insert: 0 .. ways - 1, then the padding (64 ways at most).
    std::array<uint8_t, 64> m_initial_ages{};
    // One block per set, so that a lookup touches adjacent host cache lines: the ways' tags (u32:
    // the complement of the line index, so 0 is an empty way; padded to 16 B with 0), their LRU
    // ages (u8: 0 = most recently used, ways - 1 = least; padded with 127), their ready cycles
    // (u64). Blocks start on a 64 B host line, so the tags of up to 16 ways are one host line,
    // not two. A new cache is all zero bytes (ZeroedHostBuffer): a set's ages are written, as
    // the permutation 0 .. ways - 1, by its first insert (a permutation is never all zero).
    ZeroedHostBuffer m_sets;
};

/// Accesses of one level. hits + merged + misses = accesses.
struct CacheLevelStats {
    uint64_t hits = 0;    ///< found with its data ready by cycle + latency
    uint64_t merged = 0;  ///< found in flight: waited for an earlier fill (no request below)
    uint64_t misses = 0;  ///< not found: sent to the next level
    uint64_t accesses() const { return hits + merged + misses; }
    /// Fraction of accesses served without a request to the next level ((hits + merged) /
    /// accesses); 0 when there were no accesses.
    double hit_rate() const;
};

/// When a line's data reaches the CU and which level served it.
struct LineAccess {
    uint64_t data_ready = 0;
    MemoryLevel level = MemoryLevel::kL0;
};

class CacheHierarchy {
  public:
    explicit CacheHierarchy(const TimingConfig& config);
    /// A copy holds the same lines, ages, fills in flight and counts (m_paths is relinked to
    /// the copy's own levels).
    CacheHierarchy(const CacheHierarchy& other);
    CacheHierarchy& operator=(const CacheHierarchy& other);

    /// Fetches a 128 B line for compute unit `cu` at `cycle`. `line` is the line index counted
    /// from any fixed origin (the simulator uses the lowest line of the streams; every set index
    /// is then the absolute one rotated by a constant, which gives the same hits and misses).
    /// It must be below 0xFFFFFFFF.
    LineAccess access(uint64_t cu, uint32_t line, uint64_t cycle);
    /// access(), defined in the library's private src/cache_access.h, where the simulator's
    /// fetch loop inlines it; with kL0Ways and kOuterWays (the ways of L0 and of every other
    /// level, when all_ways() says so) its set arithmetic is constant.
    template <uint32_t kL0Ways = 0, uint32_t kOuterWays = 0>
    LineAccess access_inline(uint64_t cu, uint32_t line, uint64_t cycle);
    /// Whether every L0 has `l0_ways` ways and every other level `outer_ways`.
    bool all_ways(uint32_t l0_ways, uint32_t outer_ways) const;
    /// Asks the host to bring in the tags and ages of the sets `line` maps to in the levels
    /// every CU shares (no state changes): their tables (the Infinity Cache's 16 MiB) outgrow
    /// the host's caches, and the simulator knows an instruction's lines an ALU step before it
    /// looks them up.
    void prefetch_shared_sets(uint32_t line) const;
    /// Functional warming (sampled simulation's warm-up between detailed samples, as in
    /// SMARTS, Wunderlich et al., ISCA 2003) of the levels every CU shares: the line goes
    /// through L2, then the Infinity Cache, as access() would take it (LRU updated where found,
    /// installed in each shared level that missed) with its data ready at `cycle`, but no
    /// statistics are counted and DRAM's bandwidth is not used. The per-CU L0 (16 KB) and
    /// per-array GL1 (128 KB) are left as they are: they hold the lines of the last few waves
    /// of their CU or array, which the first waves after a warm-up replace.
    void warm_shared(uint32_t line, uint64_t cycle);

    const CacheLevelStats& stats(MemoryLevel level) const {
        return m_stats[static_cast<int>(level)];
    }
    /// Lines read from DRAM (= stats(MemoryLevel::kDram).hits: DRAM serves every access).
    uint64_t dram_accesses() const { return stats(MemoryLevel::kDram).hits; }

  private:
    uint64_t dram_start(uint64_t cycle);
    template <uint32_t kWays>
    bool look_up(SetAssociativeCache& cache, int level, uint32_t line, uint64_t cycle,
                 uint8_t*& set, LineAccess& result);
    void link_paths();

    static constexpr int kCacheLevels = kMemoryLevels - 1;
    std::vector<SetAssociativeCache> m_l0;      // one per CU
    std::vector<SetAssociativeCache> m_l1;      // one per shader array
    std::vector<SetAssociativeCache> m_shared;  // L2, then the Infinity Cache when enabled
    int m_depth;                                // cache levels on every path: 3 or 4
    uint64_t m_cus_per_array;
    std::vector<SetAssociativeCache*> m_paths;  // per CU: its L0, L1, L2 [, Infinity Cache]
    uint64_t m_dram_latency;
    // DRAM bandwidth as a FIFO server in fixed point (1/65536 cycle): one line per interval.
    uint64_t m_dram_interval_fp;  // 0 = unlimited
    uint64_t m_dram_free_fp = 0;
    CacheLevelStats m_stats[kMemoryLevels];
};

}  // namespace bvhsim::timing
