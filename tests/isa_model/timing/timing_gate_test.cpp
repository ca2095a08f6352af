// Exact timing gates, in the manner of Ramulator's device_timings tests: at cycle ready - 1 a
// resource or a datum is not available, at cycle ready it is.
#include <gtest/gtest.h>

#include "timing_test_util.h"

namespace bvhsim::timing {
namespace {

using test::box32;
using test::single_cu;

// A fresh hierarchy where line 5 was requested from DRAM at cycle 100 (ready at 100 + D), then
// probed at `probe`.
struct Probe {
    LineAccess access;
    CacheLevelStats l0;
};
Probe probe_after_fill(const TimingConfig& config, uint64_t probe) {
    CacheHierarchy caches(config);
    caches.access(0, 5, 100);
    Probe result;
    result.access = caches.access(0, 5, probe);
    result.l0 = caches.stats(MemoryLevel::kL0);
    return result;
}

TEST(TimingGate, InFlightLineIsNotServedBeforeItsData) {
    const TimingConfig config = single_cu();
    const uint64_t ready = 100 + config.dram_latency_cycles;
    const uint64_t earliest_hit = ready - config.l0.latency_cycles;  // probe + L0 = ready

    const Probe early = probe_after_fill(config, earliest_hit - 1);
    EXPECT_EQ(early.access.level, MemoryLevel::kL0);
    EXPECT_EQ(early.access.data_ready, ready);  // not earliest_hit - 1 + L0 = ready - 1
    EXPECT_EQ(early.l0.merged, 1u);
    EXPECT_EQ(early.l0.hits, 0u);

    const Probe on_time = probe_after_fill(config, earliest_hit);
    EXPECT_EQ(on_time.access.data_ready, ready);
    EXPECT_EQ(on_time.l0.hits, 1u);
    EXPECT_EQ(on_time.l0.merged, 0u);

    const Probe late = probe_after_fill(config, earliest_hit + 1);
    EXPECT_EQ(late.access.data_ready, ready + 1);
    EXPECT_EQ(late.l0.hits, 1u);
}

TEST(TimingGate, MergedRequestSendsNothingBelow) {
    const TimingConfig config = single_cu();
    CacheHierarchy caches(config);
    caches.access(0, 9, 0);
    caches.access(0, 9, 1);
    EXPECT_EQ(caches.dram_accesses(), 1u);
    EXPECT_EQ(caches.stats(MemoryLevel::kL1).accesses(), 1u);
}

TEST(TimingGate, DependentInstructionIssuesExactlyWhenTheResultIsBack) {
    for (const uint64_t alu : {0u, 1u, 24u}) {
        TimingConfig config = single_cu();
        config.alu_cycles_per_iteration = alu;
        std::vector<WaveInstructionRecord> records;
        simulate(streams_from_rays({{box32(0), box32(128)}}), config, &records);
        ASSERT_EQ(records.size(), 2u);
        EXPECT_EQ(records[1].alu_ready, records[0].done);
        EXPECT_EQ(records[1].alu_start, records[0].done);
        EXPECT_EQ(records[1].issue, records[0].done + alu);  // not one cycle earlier
        EXPECT_EQ(records[1].lookup_start, records[1].issue);
    }
}

// Two waves on one CU, one slot per SIMD, 32 lanes each on the same node: both issue at A;
// wave 0 takes the L0 port at A, wave 1 at A + 1 (merging into wave 0's fill), both get the
// data at A + D; the RA takes wave 0's 32 operations from A + D and wave 1's from A + D + 32.
TEST(TimingGate, SecondWaveWaitsForThePortAndTheRayAccelerator) {
    const TimingConfig config = single_cu(2);
    const std::vector<std::vector<uint32_t>> rays(64, {box32(0)});
    std::vector<WaveInstructionRecord> records;
    const TimingReport report = simulate(streams_from_rays(rays), config, &records);
    ASSERT_EQ(records.size(), 2u);
    const auto first = test::wave_records(records, 0).at(0);
    const auto second = test::wave_records(records, 1).at(0);
    const uint64_t a = config.alu_cycles_per_iteration;
    const uint64_t d = config.dram_latency_cycles;
    EXPECT_EQ(first.issue, a);
    EXPECT_EQ(second.issue, a);
    EXPECT_EQ(first.lookup_start, a);
    EXPECT_EQ(second.lookup_start, a + 1);
    EXPECT_EQ(second.data_ready, a + d);
    EXPECT_EQ(first.ra_start, a + d);
    EXPECT_EQ(second.ra_start, a + d + 32);
    EXPECT_EQ(report.total_cycles, a + d + 32 + 31 + config.box_latency_cycles);
    EXPECT_EQ(report.cache[0].merged, 1u);
    EXPECT_EQ(report.latency.ra_wait, 32u);
    EXPECT_EQ(report.latency.l0_wait, 1u);
}

TEST(TimingGate, WavesSharingASimdSerialiseTheirAluWork) {
    TimingConfig config = single_cu(2);
    config.simds_per_cu = 1;
    std::vector<std::vector<uint32_t>> rays(33, {box32(0)});
    std::vector<WaveInstructionRecord> records;
    simulate(streams_from_rays(rays), config, &records);
    const auto second = test::wave_records(records, 1).at(0);
    EXPECT_EQ(second.alu_start, config.alu_cycles_per_iteration);
    EXPECT_EQ(second.issue, 2 * config.alu_cycles_per_iteration);
}

TEST(TimingGate, FreedSlotStartsTheNextWaveAtOnce) {
    const TimingConfig config = single_cu(1);
    std::vector<std::vector<uint32_t>> rays(64, {box32(0)});
    std::vector<WaveInstructionRecord> records;
    simulate(streams_from_rays(rays), config, &records);
    ASSERT_EQ(records.size(), 2u);
    EXPECT_EQ(records[1].alu_ready, records[0].done);
}

}  // namespace
}  // namespace bvhsim::timing
