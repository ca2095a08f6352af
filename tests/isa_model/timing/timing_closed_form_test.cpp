// Closed-form cases: expected cycle counts derived by hand from the configuration (see each
// test's comment), asserted exactly. Notation: A = alu_cycles_per_iteration, D = DRAM latency,
// L0 = L0 hit latency, B = box latency, T = triangle latency.
#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "timing_test_util.h"

namespace bvhsim::timing {
namespace {

using test::box32;
using test::single_cu;
using test::triangle;

TEST(TimingClosedForm, OneLaneColdBoxGoesToDram) {
    // ALU work [0, A), issue and L0 lookup at A, every level misses, DRAM returns at A + D, the
    // RA takes the box at A + D and answers B cycles later.
    const TimingConfig config = single_cu();
    std::vector<WaveInstructionRecord> records;
    const TimingReport report = simulate(streams_from_rays({{box32(0)}}), config, &records);
    const uint64_t a = config.alu_cycles_per_iteration;
    const uint64_t d = config.dram_latency_cycles;
    EXPECT_EQ(report.total_cycles, a + d + config.box_latency_cycles);
    EXPECT_EQ(report.total_cycles, 24u + 560u + 8u);  // the RDNA2 defaults
    ASSERT_EQ(records.size(), 1u);
    EXPECT_EQ(records[0].issue, a);
    EXPECT_EQ(records[0].lookup_start, a);
    EXPECT_EQ(records[0].data_ready, a + d);
    EXPECT_EQ(records[0].ra_start, a + d);
    EXPECT_EQ(records[0].critical_level, MemoryLevel::kDram);
    EXPECT_EQ(report.cache[0].misses, 1u);
    EXPECT_EQ(report.cache[4].hits, 1u);  // one DRAM line
    EXPECT_EQ(report.latency.alu, a);
    EXPECT_EQ(report.latency.memory[4], d);
    EXPECT_EQ(report.latency.ra, config.box_latency_cycles);
    EXPECT_EQ(report.latency.total(), report.total_cycles);
}

TEST(TimingClosedForm, OneLaneWarmBoxHitsL0) {
    // The second visit issues at (A + D + B) + A and hits L0: its data is back L0 cycles later.
    const TimingConfig config = single_cu();
    const TimingReport report = simulate(streams_from_rays({{box32(0), box32(0)}}), config);
    const uint64_t a = config.alu_cycles_per_iteration;
    const uint64_t b = config.box_latency_cycles;
    EXPECT_EQ(report.total_cycles,
              2 * a + config.dram_latency_cycles + config.l0.latency_cycles + 2 * b);
    EXPECT_EQ(report.cache[0].hits, 1u);
    EXPECT_EQ(report.cache[0].misses, 1u);
    EXPECT_EQ(report.latency.memory[0], config.l0.latency_cycles);
}

TEST(TimingClosedForm, AllLanesOnOneNodeShareOneFetch) {
    // 32 lanes, one node: one lookup, one DRAM line; the RA takes 32 operations, one a cycle,
    // so the last result is back 31 + B cycles after the data.
    const TimingConfig config = single_cu();
    const std::vector<std::vector<uint32_t>> rays(32, {box32(0)});
    const TimingReport report = simulate(streams_from_rays(rays), config);
    EXPECT_EQ(report.total_cycles, config.alu_cycles_per_iteration + config.dram_latency_cycles +
                                       31 + config.box_latency_cycles);
    EXPECT_EQ(report.cache[0].accesses(), 1u);
    EXPECT_EQ(report.node_fetches, 1u);
    EXPECT_EQ(report.node_bytes, 128u);  // one box32, fetched once for all lanes
    EXPECT_EQ(report.ra_busy_cycles, 32u);
    EXPECT_EQ(report.lane_instructions, 32u);
    EXPECT_EQ(report.wave_instructions, 1u);
    EXPECT_DOUBLE_EQ(report.simt_efficiency(), 1.0);
}

TEST(TimingClosedForm, DistinctNodesQueueOnTheL0Port) {
    // 32 lanes on 32 aligned box32 nodes = 32 lines, looked up at A, A+1, ..., A+31; DRAM
    // (0.5625 cycles per line at 512 GB/s) keeps up, so the last line is back at A + 31 + D.
    const TimingConfig config = single_cu();
    std::vector<std::vector<uint32_t>> rays;
    for (uint64_t lane = 0; lane < 32; ++lane) rays.push_back({box32(128 * lane)});
    const TimingReport report = simulate(streams_from_rays(rays), config);
    const uint64_t data = config.alu_cycles_per_iteration + 31 + config.dram_latency_cycles;
    EXPECT_EQ(report.total_cycles, data + 31 + config.box_latency_cycles);
    EXPECT_EQ(report.cache[0].accesses(), 32u);
    EXPECT_EQ(report.unique_lines, 32u);
}

TEST(TimingClosedForm, DramBandwidthBoundsAWideLookup) {
    // Four lookups a cycle: line i asks DRAM at A + i/4, but DRAM serves one line every
    // 2.25 GHz * 128 B / 512 GB/s = 0.5625 cycles, so line i starts at A + 0.5625 i and the
    // last at A + ceil(0.5625 * 31) = A + 18.
    TimingConfig config = single_cu();
    config.l0_lines_per_cycle = 4;
    std::vector<std::vector<uint32_t>> rays;
    for (uint64_t lane = 0; lane < 32; ++lane) rays.push_back({box32(128 * lane)});
    const TimingReport report = simulate(streams_from_rays(rays), config);
    const uint64_t a = config.alu_cycles_per_iteration;
    EXPECT_EQ(report.total_cycles,
              a + 18 + config.dram_latency_cycles + 31 + config.box_latency_cycles);
    config.dram_bandwidth_gb_per_s = 0.0;  // unlimited: the last lookup is at A + 7
    EXPECT_EQ(simulate(streams_from_rays(rays), config).total_cycles,
              a + 7 + config.dram_latency_cycles + 31 + config.box_latency_cycles);
}

TEST(TimingClosedForm, Box32AtAnOddSlotSpansTwoLines) {
    // A box32 at byte 64 covers bytes 64..191: lines 0 and 1, looked up at A and A + 1.
    const TimingConfig config = single_cu();
    const TimingReport report = simulate(streams_from_rays({{box32(64)}}), config);
    EXPECT_EQ(report.total_cycles, config.alu_cycles_per_iteration + 1 +
                                       config.dram_latency_cycles + config.box_latency_cycles);
    EXPECT_EQ(report.cache[0].accesses(), 2u);
    EXPECT_EQ(report.unique_lines, 2u);
}

TEST(TimingClosedForm, TwoTriangleNodesInOneLineShareTheLine) {
    // Triangles at bytes 0 and 64 are two nodes in one line: one lookup, two RA operations,
    // the second entering one cycle after the first: done = data + 1 + T.
    const TimingConfig config = single_cu();
    const TimingReport report =
        simulate(streams_from_rays({{triangle(0)}, {triangle(64)}}), config);
    EXPECT_EQ(report.total_cycles, config.alu_cycles_per_iteration + config.dram_latency_cycles +
                                       1 + config.triangle_latency_cycles);
    EXPECT_EQ(report.cache[0].accesses(), 1u);
    EXPECT_EQ(report.node_fetches, 2u);
    EXPECT_EQ(report.node_bytes, 128u);  // two 64 B triangle nodes
    EXPECT_EQ(report.triangle_instructions, 2u);
}

TEST(TimingClosedForm, NodeBytesAreTheFormatsNodeSizes) {
    // A box16, a box32 and a triangle node (docs/instruction.md §5: 64, 128 and 64 bytes):
    // the bytes the lane requests, whatever lines they fall in.
    const TimingReport report =
        simulate(streams_from_rays({{test::box16(0), box32(128), triangle(256)}}), single_cu());
    EXPECT_EQ(report.node_fetches, 3u);
    EXPECT_EQ(report.node_bytes, 64u + 128u + 64u);
}

TEST(TimingClosedForm, OneLaneLongColdStream) {
    // One lane, every node new: each iteration costs A + D + (B or T), strictly in sequence.
    const TimingConfig config = single_cu();
    std::vector<uint32_t> ray;
    uint64_t expected = 0;
    for (uint64_t i = 0; i < 20; ++i) {
        const bool box = i % 3 != 2;
        ray.push_back(box ? box32(128 * i) : triangle(128 * i));
        expected += config.alu_cycles_per_iteration + config.dram_latency_cycles +
                    (box ? config.box_latency_cycles : config.triangle_latency_cycles);
    }
    const TimingReport report = simulate(streams_from_rays({ray}), config);
    EXPECT_EQ(report.total_cycles, expected);
    EXPECT_DOUBLE_EQ(report.simt_efficiency(), 1.0 / 32.0);
}

// Per iteration k of a wave whose lines all hit L0 and that has the CU to itself:
// A + (u_k - 1) + L0 + (n_k - 1) + B, with u_k distinct lines and n_k active lanes (box nodes).
uint64_t all_l0_wave_cycles(const std::vector<std::vector<uint32_t>>& rays,
                            const TimingConfig& config) {
    uint64_t cycles = 0;
    for (uint64_t k = 0;; ++k) {
        std::set<uint64_t> lines;
        uint64_t active = 0;
        for (const auto& ray : rays) {
            if (k >= ray.size()) continue;
            ++active;
            lines.insert(bvh_node_byte_offset(ray[k]) / 128);  // aligned box32: one line
        }
        if (active == 0) return cycles;
        cycles += config.alu_cycles_per_iteration + (lines.size() - 1) + config.l0.latency_cycles +
                  (active - 1) + config.box_latency_cycles;
    }
}

TEST(TimingClosedForm, SecondPassOverABvhThatFitsL0HitsEverywhere) {
    // 48 aligned box32 nodes = 48 lines over L0's 32 sets x 4 ways: they all fit. Wave 0 warms
    // L0; wave 1 runs the same streams afterwards (one slot) and must hit on every line.
    const TimingConfig config = single_cu();
    std::mt19937_64 rng(7);
    std::vector<std::vector<uint32_t>> wave(32);
    for (auto& ray : wave) {
        ray.resize(1 + rng() % 12);
        for (uint32_t& pointer : ray) pointer = box32(128 * (rng() % 48));
    }
    std::vector<std::vector<uint32_t>> both = wave;
    both.insert(both.end(), wave.begin(), wave.end());
    std::vector<WaveInstructionRecord> records;
    const TimingReport first = simulate(streams_from_rays(wave), config);
    const TimingReport report = simulate(streams_from_rays(both), config, &records);
    const auto second = test::wave_records(records, 1);
    ASSERT_FALSE(second.empty());
    EXPECT_EQ(second.front().alu_ready, first.total_cycles);
    EXPECT_EQ(report.total_cycles - first.total_cycles, all_l0_wave_cycles(wave, config));
    uint64_t second_lookups = 0;
    for (const auto& record : second) {
        second_lookups += record.unique_lines;
        EXPECT_EQ(record.critical_level, MemoryLevel::kL0);
    }
    EXPECT_EQ(report.cache[0].hits - first.cache[0].hits, second_lookups);
    EXPECT_EQ(report.cache[0].misses, first.cache[0].misses);
}

TEST(TimingClosedForm, SimtEfficiencyOfADivergentWave) {
    // Lane i runs i + 1 instructions: 32 iterations, sum(1..32) = 528 lane instructions.
    std::vector<std::vector<uint32_t>> rays;
    for (uint64_t lane = 0; lane < 32; ++lane) rays.emplace_back(lane + 1, box32(0));
    const TimingReport report = simulate(streams_from_rays(rays), single_cu());
    EXPECT_EQ(report.wave_instructions, 32u);
    EXPECT_EQ(report.lane_instructions, 528u);
    EXPECT_DOUBLE_EQ(report.simt_efficiency(), 528.0 / (32.0 * 32.0));
}

TEST(TimingClosedForm, IterationsTakeEachLanesNextEntryPastEndedAndEmptyLanes) {
    // Lanes {X, Y, Z}, {}, {X}, {X, Y} (X, Y, Z on lines of their own): iteration k issues the
    // k-th entry of every lane still going, so the rows are {X, X, X}, {Y, Y}, {Z}: one line
    // each. An entry taken from the wrong lane or iteration would fetch a second line.
    const uint32_t x = box32(0), y = box32(128), z = box32(256);
    std::vector<WaveInstructionRecord> records;
    const TimingReport report =
        simulate(streams_from_rays({{x, y, z}, {}, {x}, {x, y}}), single_cu(), &records);
    ASSERT_EQ(records.size(), 3u);
    const uint64_t active[] = {3, 2, 1};
    for (uint64_t k = 0; k < 3; ++k) {
        EXPECT_EQ(records[k].iteration, k);
        EXPECT_EQ(records[k].active_lanes, active[k]);
        EXPECT_EQ(records[k].unique_lines, 1u);
    }
    EXPECT_EQ(report.lane_instructions, 6u);
    EXPECT_EQ(report.node_fetches, 3u);
    EXPECT_EQ(report.node_bytes, 3u * 128u);  // per wave instruction: X, Y, Z once each
}

TEST(TimingClosedForm, EmptyBatchAndEmptyRays) {
    const TimingReport none = simulate(streams_from_rays({}), TimingConfig{});
    EXPECT_EQ(none.total_cycles, 0u);
    EXPECT_EQ(none.waves, 0u);
    const TimingReport empty = simulate(streams_from_rays({{}, {}}), TimingConfig{});
    EXPECT_EQ(empty.total_cycles, 0u);
    EXPECT_EQ(empty.waves, 1u);
    EXPECT_EQ(empty.wave_instructions, 0u);
}

}  // namespace
}  // namespace bvhsim::timing
