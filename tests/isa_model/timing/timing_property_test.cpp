// Properties over random streams: monotonicity, the LOD test's extra cycles, determinism,
// accounting identities, LRU against a reference model.
//
// Monotonicity is asserted where the model guarantees it: one CU and one resident wave, so that
// the order of accesses does not depend on timing (with several waves or CUs a faster access can
// reorder later ones and change LRU contents: a scheduling anomaly, README "left out").
#include <algorithm>
#include <list>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "timing_test_util.h"

namespace bvhsim::timing {
namespace {

using test::box32;
using test::random_rays;
using test::single_cu;
using test::triangle;

struct Size {
    uint64_t rays, max_length, nodes;
};
const Size kSizes[] = {{32, 8, 40}, {100, 30, 400}, {300, 40, 6000}, {64, 60, 100000}};

TEST(TimingProperty, LargerL2NeverCostsCycles) {
    for (const Size& size : kSizes) {
        for (uint64_t seed = 1; seed <= 3; ++seed) {
            const InstructionStreams streams =
                streams_from_rays(random_rays(seed, size.rays, size.max_length, size.nodes));
            TimingConfig small = single_cu();
            small.infinity_cache_enabled = false;
            small.l1.size_bytes = 8 * 1024;
            small.l2.size_bytes = 16 * 1024;
            TimingConfig large = small;
            large.l2.size_bytes *= 2;
            large.l2.ways *= 2;  // same sets, more ways: LRU contents include the smaller's
            const TimingReport a = simulate(streams, small);
            const TimingReport b = simulate(streams, large);
            EXPECT_LE(b.total_cycles, a.total_cycles) << size.nodes << " seed " << seed;
            EXPECT_LE(b.cache[4].hits, a.cache[4].hits);
        }
    }
}

TEST(TimingProperty, LargerL0NeverCostsCyclesWhenL1HoldsEverything) {
    for (const Size& size : kSizes) {
        const InstructionStreams streams =
            streams_from_rays(random_rays(11, size.rays, size.max_length, size.nodes));
        TimingConfig small = single_cu();
        small.l1.size_bytes = 16 * 1024 * 1024;  // the whole node range: only cold misses
        TimingConfig large = small;
        large.l0.size_bytes *= 4;
        large.l0.ways *= 4;
        EXPECT_LE(simulate(streams, large).total_cycles, simulate(streams, small).total_cycles);
    }
}

TEST(TimingProperty, LongerLatencyNeverSavesCycles) {
    for (const Size& size : kSizes) {
        const InstructionStreams streams =
            streams_from_rays(random_rays(5, size.rays, size.max_length, size.nodes));
        TimingConfig base = single_cu();
        TimingConfig slow = base;
        slow.dram_latency_cycles += 100;
        slow.l1.latency_cycles += 3;
        slow.triangle_latency_cycles += 1;
        EXPECT_GE(simulate(streams, slow).total_cycles, simulate(streams, base).total_cycles);
    }
}

// Every (ray, k) on its own node: all accesses are cold misses. Merging some lanes onto their
// instruction's first active lane leaves a subset of cold misses per instruction.
TEST(TimingProperty, FewerFetchesNeverCostCycles) {
    for (uint64_t seed = 1; seed <= 6; ++seed) {
        std::mt19937_64 rng(seed);
        std::vector<std::vector<uint32_t>> rays(32 * (1 + seed % 3));
        uint64_t next_node = 0;
        for (auto& ray : rays) {
            ray.resize(1 + rng() % 20);
            for (uint32_t& pointer : ray) pointer = box32(128 * next_node++);
        }
        std::vector<std::vector<uint32_t>> merged = rays;
        for (size_t wave = 0; wave < rays.size(); wave += 32) {
            for (size_t k = 0; k < 20; ++k) {
                size_t leader = wave;
                while (leader < wave + 32 && k >= rays[leader].size()) ++leader;
                for (size_t lane = leader + 1; lane < wave + 32; ++lane) {
                    if (k < rays[lane].size() && rng() % 2) merged[lane][k] = rays[leader][k];
                }
            }
        }
        TimingConfig config = single_cu();
        config.l0_lines_per_cycle = 1 + seed % 4;  // some runs DRAM-bandwidth bound
        const TimingReport all = simulate(streams_from_rays(rays), config);
        const TimingReport fewer = simulate(streams_from_rays(merged), config);
        ASSERT_LT(fewer.node_fetches, all.node_fetches);
        EXPECT_LE(fewer.total_cycles, all.total_cycles) << "seed " << seed;
    }
}

TEST(TimingProperty, ShorterStreamsNeverCostCyclesWithPerfectMemory) {
    TimingConfig config = single_cu();
    for (CacheLevelConfig* level : {&config.l0, &config.l1, &config.l2, &config.infinity_cache}) {
        level->latency_cycles = 0;
    }
    config.dram_latency_cycles = 0;
    const auto rays = random_rays(3, 96, 30, 500);
    auto shorter = rays;
    for (auto& ray : shorter) ray.resize(ray.size() - ray.size() / 3);
    EXPECT_LE(simulate(streams_from_rays(shorter), config).total_cycles,
              simulate(streams_from_rays(rays), config).total_cycles);
}

TEST(TimingProperty, LodAddsItsCyclesOnBoxNodesOnly) {
    const TimingConfig config = single_cu();
    // One lane: a serial chain, so every box instruction adds exactly lod_extra_latency_cycles.
    const std::vector<uint32_t> ray = {box32(0), triangle(128), box32(256), test::box16(384),
                                       triangle(512)};
    const TimingReport base = simulate(streams_from_rays({ray}, false), config);
    const TimingReport lod = simulate(streams_from_rays({ray}, true), config);
    EXPECT_EQ(lod.total_cycles - base.total_cycles, 3 * config.lod_extra_latency_cycles);
    EXPECT_TRUE(lod.lod);
    // Triangles only: no difference at all.
    const std::vector<uint32_t> triangles = {triangle(0), triangle(64), triangle(128)};
    EXPECT_EQ(simulate(streams_from_rays({triangles}, true), config).total_cycles,
              simulate(streams_from_rays({triangles}, false), config).total_cycles);
    // lod_extra_latency_cycles = 0: the extended instruction times exactly like the baseline.
    TimingConfig free_lod = config;
    free_lod.lod_extra_latency_cycles = 0;
    const auto rays = random_rays(9, 200, 25, 3000);
    EXPECT_EQ(simulate(streams_from_rays(rays, true), free_lod).total_cycles,
              simulate(streams_from_rays(rays, false), free_lod).total_cycles);
}

TEST(TimingProperty, SameInputSameReport) {
    const auto rays = random_rays(21, 5000, 30, 20000);
    const InstructionStreams streams = streams_from_rays(rays);
    TimingConfig config;
    config.compute_units = 8;
    const std::string first = simulate(streams, config).to_json().dump();
    const InstructionStreams copy = streams_from_rays(rays);
    EXPECT_EQ(simulate(copy, config).to_json().dump(), first);
}

TEST(TimingProperty, AccountingIdentities) {
    const InstructionStreams streams = streams_from_rays(random_rays(4, 3000, 30, 50000));
    for (const bool infinity_cache : {true, false}) {
        TimingConfig config;
        config.compute_units = 12;
        config.gpu_scale = 1.0;           // all 12 CUs, not a GPU sized to 3000 rays
        config.cus_per_shader_array = 5;  // a partial last shader array
        config.infinity_cache_enabled = infinity_cache;
        const TimingReport report = simulate(streams, config);
        // Phases of every iteration add up to every wave's lifetime.
        EXPECT_EQ(report.latency.total(), report.wave_cycles);
        EXPECT_EQ(report.ra_busy_cycles, report.lane_instructions);
        EXPECT_EQ(report.ra_idle_cycles() + report.ra_busy_cycles,
                  config.compute_units * report.total_cycles);
        EXPECT_EQ(report.box_instructions + report.triangle_instructions, report.lane_instructions);
        EXPECT_EQ(report.cache[1].accesses(), report.cache[0].misses);
        EXPECT_EQ(report.cache[2].accesses(), report.cache[1].misses);
        const uint64_t to_dram = infinity_cache ? report.cache[3].misses : report.cache[2].misses;
        EXPECT_EQ(report.cache[4].hits, to_dram);
        EXPECT_EQ(report.cache[3].accesses(), infinity_cache ? report.cache[2].misses : 0u);
        EXPECT_LE(report.unique_lines, report.cache[4].hits);
        EXPECT_LE(report.node_fetches, report.lane_instructions);
    }
}

TEST(TimingProperty, WaveDistribution) {
    const auto rays = random_rays(2, 32 * 10, 3, 100);
    TimingConfig config;
    config.compute_units = 4;
    config.gpu_scale = 1.0;
    config.wave_distribution = WaveDistribution::kRoundRobin;  // the default is dynamic
    std::vector<WaveInstructionRecord> records;
    simulate(streams_from_rays(rays), config, &records);
    for (const auto& record : records) EXPECT_EQ(record.cu, record.wave % 4);
    config.wave_distribution = WaveDistribution::kBlocked;  // blocks of ceil(10 / 4) = 3
    records.clear();
    simulate(streams_from_rays(rays), config, &records);
    for (const auto& record : records) EXPECT_EQ(record.cu, record.wave / 3);
}

// True LRU against a list-based reference, for ways that do and do not fill SIMD blocks.
TEST(TimingProperty, CacheIsTrueLru) {
    for (const uint64_t ways : {1u, 2u, 3u, 4u, 5u, 8u, 16u, 17u, 32u, 64u}) {
        const uint64_t sets = 4;
        SetAssociativeCache cache({128 * ways * sets, ways, 1}, 128);
        std::vector<std::list<uint32_t>> reference(sets);
        std::mt19937 rng(static_cast<uint32_t>(ways));
        for (int step = 0; step < 20000; ++step) {
            const uint32_t line = rng() % static_cast<uint32_t>(3 * ways * sets);
            auto& set = reference[line % sets];
            const auto it = std::find(set.begin(), set.end(), line);
            uint64_t ready = 0;
            const bool hit = cache.find(line, ready);
            ASSERT_EQ(hit, it != set.end()) << ways << " ways, step " << step;
            if (hit) {
                EXPECT_EQ(ready, line * 10u);
                set.erase(it);
            } else {
                cache.insert(line, line * 10u);
                if (set.size() == ways) set.pop_back();
            }
            set.push_front(line);
        }
    }
}

}  // namespace
}  // namespace bvhsim::timing
