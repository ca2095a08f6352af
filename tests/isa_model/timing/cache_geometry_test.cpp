// The fetch loop's lookups with the default geometry's constant set arithmetic
// (CacheHierarchy::access_inline<4, 16>, isa_model/timing/src/cache_access.h) against the general
// ones (<0, 0>, what every other geometry takes): the same line accesses on two equal
// hierarchies must give the same data-ready cycles, levels and counts, access by access.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "cache_access.h"  // private to the library: the inline lookups

namespace bvhsim::timing {
namespace {

TimingConfig small_default_gpu() {
    TimingConfig config;  // the RDNA2 default's caches, on fewer CUs
    config.compute_units = 4;
    return config;
}

TEST(CacheGeometry, DefaultWaysAreRecognisedAndOthersAreNot) {
    EXPECT_TRUE(CacheHierarchy(small_default_gpu()).all_ways(4, 16));
    TimingConfig other = small_default_gpu();
    other.l1.ways = 8;
    EXPECT_FALSE(CacheHierarchy(other).all_ways(4, 16));
    other = small_default_gpu();
    other.infinity_cache.ways = 32;
    EXPECT_FALSE(CacheHierarchy(other).all_ways(4, 16));
}

TEST(CacheGeometry, ConstantSetArithmeticGivesTheGeneralLookupsResults) {
    const TimingConfig config = small_default_gpu();
    CacheHierarchy fixed(config), general(config);
    std::mt19937 random(7);
    // Lines from a hot range (L0 and GL1 hits), a warm one (L2) and a wide one (Infinity Cache
    // and DRAM), so every level hits and misses.
    std::uniform_int_distribution<uint32_t> hot(0, 255), warm(0, 1u << 14), wide(0, 1u << 22);
    std::uniform_int_distribution<int> pick(0, 9), cu(0, 3), step(0, 3);
    uint64_t cycle = 0;
    for (int i = 0; i < 200000; ++i) {
        const int which = pick(random);
        const uint32_t line = which < 6 ? hot(random) : which < 9 ? warm(random) : wide(random);
        const uint64_t unit = static_cast<uint64_t>(cu(random));
        cycle += static_cast<uint64_t>(step(random));
        const LineAccess a = fixed.access_inline<4, 16>(unit, line, cycle);
        const LineAccess b = general.access_inline<0, 0>(unit, line, cycle);
        ASSERT_EQ(a.data_ready, b.data_ready) << "access " << i;
        ASSERT_EQ(a.level, b.level) << "access " << i;
    }
    for (int level = 0; level < kMemoryLevels; ++level) {
        const auto memory = static_cast<MemoryLevel>(level);
        EXPECT_EQ(fixed.stats(memory).hits, general.stats(memory).hits) << level;
        EXPECT_EQ(fixed.stats(memory).merged, general.stats(memory).merged) << level;
        EXPECT_EQ(fixed.stats(memory).misses, general.stats(memory).misses) << level;
        EXPECT_GT(fixed.stats(memory).hits, 0u) << level;  // the stream reaches every level
        if (memory != MemoryLevel::kDram) {
            EXPECT_GT(fixed.stats(memory).misses, 0u) << level;
        }
    }
}

}  // namespace
}  // namespace bvhsim::timing
