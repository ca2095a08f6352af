// The L0 tag port takes l0_lines_per_cycle lookups a cycle, so an instruction of n distinct
// lines holds it for ceil(n / rate) cycles (isa_model/timing/README.md). With n a multiple of
// the rate, or rate 1, rounding up and rounding down agree; these cases need the remainder.
#include <gtest/gtest.h>

#include "bvhsim/timing/simulate.h"
#include "timing_test_util.h"

namespace bvhsim::timing {
namespace {

using test::box32;

// Wave 0: lanes 0..lines-1 on distinct aligned box32 nodes (one 128 B line each), the other
// lanes on the first of them. Wave 1: every lane on node 0. Both waves issue at A on one CU.
std::vector<std::vector<uint32_t>> two_waves(uint64_t lines) {
    std::vector<std::vector<uint32_t>> rays;
    for (uint64_t lane = 0; lane < 32; ++lane)
        rays.push_back({box32(lane < lines ? 128 * lane : 0)});
    for (uint64_t lane = 0; lane < 32; ++lane) rays.push_back({box32(0)});
    return rays;
}

uint64_t second_wave_lookup_start(uint64_t lines, uint64_t rate) {
    TimingConfig config = test::single_cu(2);
    config.l0_lines_per_cycle = rate;
    std::vector<WaveInstructionRecord> records;
    simulate(streams_from_rays(two_waves(lines)), config, &records);
    const auto first = test::wave_records(records, 0).at(0);
    EXPECT_EQ(first.unique_lines, lines);
    EXPECT_EQ(first.lookup_start, config.alu_cycles_per_iteration);
    return test::wave_records(records, 1).at(0).lookup_start - first.lookup_start;
}

TEST(TimingPortRounding, APartialLastCycleStillHoldsThePort) {
    EXPECT_EQ(second_wave_lookup_start(5, 4), 2u) << "5 lines at 4 a cycle: 2 cycles";
    EXPECT_EQ(second_wave_lookup_start(1, 4), 1u) << "1 line at 4 a cycle: 1 cycle";
    EXPECT_EQ(second_wave_lookup_start(7, 2), 4u) << "7 lines at 2 a cycle: 4 cycles";
}

TEST(TimingPortRounding, WholeCyclesAgreeWithTheRate) {
    EXPECT_EQ(second_wave_lookup_start(8, 4), 2u);
    EXPECT_EQ(second_wave_lookup_start(3, 1), 3u);
}

}  // namespace
}  // namespace bvhsim::timing
