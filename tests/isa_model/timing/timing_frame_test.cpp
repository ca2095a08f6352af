// Frames of dispatches (FrameSimulator), dynamic dispatch, gpu.scale, the regime and the
// sensitivity band.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "bvh_node_pointer.h"
#include "bvhsim/timing/sensitivity.h"
#include "timing_test_util.h"

namespace bvhsim::timing {
namespace {

using test::box32;
using test::random_rays;
using test::single_cu;
using test::triangle;

TimingConfig full(uint64_t compute_units, uint64_t waves_per_cu) {
    TimingConfig config;
    config.compute_units = compute_units;
    config.waves_per_cu = waves_per_cu;
    config.gpu_scale = 1.0;
    return config;
}

// `waves` waves whose 32 lanes all walk the same short stream.
InstructionStreams identical_waves(uint64_t waves) {
    const std::vector<uint32_t> stream = {box32(0), box32(128), box32(1024), triangle(4096)};
    return streams_from_rays(std::vector<std::vector<uint32_t>>(waves * kWaveSize, stream));
}

TEST(TimingFrame, DynamicDispatchEqualsRoundRobinWhenEveryWaveIsEqual) {
    for (const uint64_t waves : {3u, 8u, 40u, 41u}) {
        TimingConfig config = full(4, 2);
        const InstructionStreams streams = identical_waves(waves);
        const TimingReport dynamic = simulate(streams, config);
        config.wave_distribution = WaveDistribution::kRoundRobin;
        const TimingReport round_robin = simulate(streams, config);
        EXPECT_EQ(dynamic.total_cycles, round_robin.total_cycles) << waves << " waves";
        EXPECT_EQ(dynamic.wave_cycles, round_robin.wave_cycles) << waves << " waves";
        EXPECT_EQ(dynamic.lane_instructions, round_robin.lane_instructions);
    }
}

TEST(TimingFrame, DynamicDispatchGivesAFreedSlotTheNextWave) {
    // Wave 0 is long, waves 1..4 short, on 2 CUs with 1 slot each: round robin leaves waves
    // 2 and 4 behind the long wave 0 on CU 0; dynamic sends them to the free CU 1.
    std::vector<std::vector<uint32_t>> rays(5 * kWaveSize, {box32(0)});
    for (uint64_t lane = 0; lane < kWaveSize; ++lane)
        rays[lane] = std::vector<uint32_t>(40, box32(64 * 1024));
    TimingConfig config = full(2, 1);
    std::vector<WaveInstructionRecord> records;
    const TimingReport dynamic = simulate(streams_from_rays(rays), config, &records);
    for (const auto& record : records) {
        if (record.wave != 0) {
            EXPECT_EQ(record.cu, 1u) << "wave " << record.wave;
        }
    }
    config.wave_distribution = WaveDistribution::kRoundRobin;
    EXPECT_LT(dynamic.total_cycles, simulate(streams_from_rays(rays), config).total_cycles);
}

TEST(TimingFrame, StreamsAppendedInPiecesGiveTheSameBits) {
    const auto rays = random_rays(7, 3000, 25, 4000);
    const InstructionStreams whole = streams_from_rays(rays);
    for (const auto distribution : {WaveDistribution::kDynamic, WaveDistribution::kRoundRobin}) {
        TimingConfig config = full(6, 4);
        config.wave_distribution = distribution;
        const std::string expected = simulate(whole, config).to_json().dump();
        FrameSimulator frame(config, ray_count(whole));
        frame.begin_dispatch(false);
        for (size_t first = 0; first < rays.size(); first += 97) {  // pieces across waves
            const std::vector<std::vector<uint32_t>> piece(
                rays.begin() + static_cast<ptrdiff_t>(first),
                rays.begin() + static_cast<ptrdiff_t>(std::min(rays.size(), first + 97)));
            InstructionStreams streams = streams_from_rays(piece);
            frame.append(streams);
            // The model keeps what it still needs: the caller may reuse its buffer at once.
            std::fill(streams.node_pointers.begin(), streams.node_pointers.end(), 0xFFFFFFC0u);
        }
        EXPECT_EQ(frame.end_dispatch().to_json().dump(), expected);
    }
}

TEST(TimingFrame, ACopyBetweenDispatchesContinuesAsTheWholeFrame) {
    // Two frames share a first dispatch: each continuation of a copy made after it gives the
    // frame simulated from the start, bit for bit, and neither disturbs the other.
    const InstructionStreams first = streams_from_rays(random_rays(3, 900, 25, 4000));
    const std::vector<InstructionStreams> seconds = {
        streams_from_rays(random_rays(4, 700, 20, 4000)),
        streams_from_rays(random_rays(5, 800, 30, 4000), true)};
    for (const bool warm : {true, false}) {
        TimingConfig config = full(6, 4);
        config.warm_across_dispatches = warm;
        std::vector<WaveInstructionRecord> records;
        FrameSimulator prefix(config, ray_count(first), &records);
        prefix.begin_dispatch(false);
        prefix.append(first);
        prefix.end_dispatch();
        const size_t prefix_records = records.size();
        FrameSimulator twin = prefix.copy();
        for (size_t k = 0; k < seconds.size(); ++k) {
            FrameSimulator& machine = k == 0 ? twin : prefix;
            const std::vector<InstructionStreams> whole{first, seconds[k]};
            const FrameReport expected = simulate_frame(whole, config);
            machine.begin_dispatch(seconds[k].lod);
            machine.append(seconds[k]);
            EXPECT_EQ(machine.end_dispatch().to_json().dump(),
                      expected.dispatches[1].to_json().dump())
                << "continuation " << k << (warm ? " warm" : " cold");
            EXPECT_EQ(machine.frame().to_json().dump(), expected.frame.to_json().dump());
        }
        EXPECT_GT(records.size(), prefix_records) << "the original still records";
        FrameSimulator open(config, 10);
        open.begin_dispatch(false);
        EXPECT_THROW(open.copy(), std::logic_error);
    }
}

TEST(TimingFrame, WarmSecondFrameNeverTakesMoreCyclesThanACold) {
    // One CU with one slot: the access order does not depend on timing, so warmer caches can
    // only help (README: monotonicity).
    for (uint64_t seed = 1; seed <= 5; ++seed) {
        const InstructionStreams streams = streams_from_rays(random_rays(seed, 200, 30, 3000));
        TimingConfig config = single_cu();
        const std::vector<InstructionStreams> two{streams, streams};
        const FrameReport warm = simulate_frame(two, config);
        ASSERT_EQ(warm.dispatches.size(), 2u);
        EXPECT_LE(warm.dispatches[1].total_cycles, warm.dispatches[0].total_cycles);
        EXPECT_EQ(warm.dispatches[0].total_cycles, simulate(streams, config).total_cycles);
        EXPECT_EQ(warm.frame.total_cycles,
                  warm.dispatches[0].total_cycles + warm.dispatches[1].total_cycles);
        EXPECT_LT(warm.dispatches[1].cache[4].hits, warm.dispatches[0].cache[4].hits);
        config.warm_across_dispatches = false;  // cold per dispatch: the same twice
        const FrameReport cold = simulate_frame(two, config);
        EXPECT_EQ(cold.dispatches[1].total_cycles, cold.dispatches[0].total_cycles);
        EXPECT_EQ(cold.dispatches[1].cache[4].hits, cold.dispatches[0].cache[4].hits);
    }
}

TEST(TimingFrame, DispatchesOfAFrameRunOneAfterAnother) {
    const InstructionStreams a = streams_from_rays(random_rays(3, 500, 20, 2000));
    const InstructionStreams b = streams_from_rays(random_rays(4, 700, 20, 2000));
    std::vector<WaveInstructionRecord> records;
    FrameSimulator frame(full(4, 4), 0, &records);
    frame.begin_dispatch(false);
    frame.append(a);
    const TimingReport first = frame.end_dispatch();
    const size_t first_records = records.size();
    frame.begin_dispatch(true);
    frame.append(b);
    const TimingReport second = frame.end_dispatch();
    for (size_t i = first_records; i < records.size(); ++i)
        EXPECT_GE(records[i].alu_ready, first.total_cycles);  // after the first dispatch
    const TimingReport whole = frame.frame();
    EXPECT_EQ(whole.dispatches, 2u);
    EXPECT_EQ(whole.rays, 1200u);
    EXPECT_EQ(whole.total_cycles, first.total_cycles + second.total_cycles);
    EXPECT_EQ(whole.lane_instructions, first.lane_instructions + second.lane_instructions);
    EXPECT_LE(whole.unique_lines, first.unique_lines + second.unique_lines);
    EXPECT_THROW(frame.begin_dispatch(false, 4096), std::invalid_argument);  // another base
}

TEST(TimingFrame, GpuScaleRule) {
    const TimingConfig config;  // 72 CUs, 9 per shader array, 512 GB/s, scale auto
    const ScaledGpu ninth = scale_gpu(config, kReferenceFrameRays / 9);
    EXPECT_DOUBLE_EQ(ninth.scale, 1.0 / 9.0);
    EXPECT_EQ(ninth.compute_units, 8u);
    EXPECT_EQ(ninth.shader_arrays, 1u);
    EXPECT_DOUBLE_EQ(ninth.dram_bandwidth_gb_per_s, 512.0 * 8.0 / 72.0);
    EXPECT_DOUBLE_EQ(scale_gpu(config, 4 * kReferenceFrameRays).scale, 1.0);  // at most 1
    EXPECT_EQ(scale_gpu(config, 10).compute_units, 1u);                       // at least 1 CU
    TimingConfig half = config;
    half.gpu_scale = 0.5;
    EXPECT_EQ(scale_gpu(half, 10).compute_units, 36u);  // an explicit scale ignores the rays
    EXPECT_EQ(scale_gpu(half, 10).shader_arrays, 4u);
    const TimingReport report = simulate(identical_waves(4), half);
    EXPECT_EQ(report.gpu.compute_units, 36u);
    EXPECT_EQ(report.config.compute_units, 72u);  // the echo keeps the full GPU
    EXPECT_EQ(report.to_json()["config"]["gpu"]["scale"], 0.5);
}

// The relative cycles of a culled against a full workload at scale F on N rays match those at
// scale 1 on N / F rays: the regime (waves per slot, bandwidth per CU) is the same. Each is
// timed as the second dispatch of a frame that ran it once before (the caches' compulsory
// misses, which a workload F times larger spreads over F times more rays, are then gone).
// Tolerance 0.02: random streams over a node set that L2 holds, 12 waves per slot.
TEST(TimingFrame, ScalingByFOnAnFTimesLargerWorkloadKeepsRelativeCycles) {
    const uint64_t small_rays = 8 * 9 * 4 * 12 * kWaveSize / 8;  // 9 CUs x 4 slots x 12 waves
    auto relative = [](uint64_t rays, double scale) {
        auto full_rays = random_rays(11, rays, 24, 6000);
        auto culled = full_rays;
        for (auto& ray : culled) ray.resize((ray.size() * 3 + 3) / 4);
        TimingConfig config;
        config.waves_per_cu = 4;
        config.gpu_scale = scale;
        auto second_time = [&](const InstructionStreams& streams) {
            const std::vector<InstructionStreams> twice{streams, streams};
            return simulate_frame(twice, config).dispatches[1];
        };
        const auto exact = second_time(streams_from_rays(full_rays));
        const auto lod = second_time(streams_from_rays(culled, true));
        EXPECT_DOUBLE_EQ(exact.regime().waves_per_slot, 12.0);
        return static_cast<double>(lod.total_cycles) / static_cast<double>(exact.total_cycles);
    };
    const double at_one_eighth = relative(small_rays, 0.125);  // 9 CUs
    const double at_full = relative(8 * small_rays, 1.0);      // 72 CUs
    EXPECT_NEAR(at_one_eighth, at_full, 0.02);
}

TEST(TimingFrame, TotalOverBalancedIsOneForAPerfectlyBalancedWorkload) {
    // Identical waves, one slot per CU, two waves per CU: every slot is busy for the same time.
    const TimingReport report = simulate(identical_waves(8), full(4, 1));
    const Regime regime = report.regime();
    EXPECT_DOUBLE_EQ(regime.waves_per_slot, 2.0);
    EXPECT_DOUBLE_EQ(regime.total_over_balanced, 1.0);
    // One long wave among short ones is tail-dominated.
    std::vector<std::vector<uint32_t>> rays(8 * kWaveSize, {box32(0)});
    rays[0] = std::vector<uint32_t>(60, box32(0));
    EXPECT_GT(simulate(streams_from_rays(rays), full(4, 1)).regime().total_over_balanced, 1.25);
}

TEST(TimingFrame, BoundFollowsTheDocumentedRule) {
    // All lanes on one cached node: the RA takes 32 operations per instruction, memory is idle.
    std::vector<std::vector<uint32_t>> rays(64 * kWaveSize, std::vector<uint32_t>(50, box32(0)));
    TimingConfig ra_bound = full(1, 16);
    const Regime busy = simulate(streams_from_rays(rays), ra_bound).regime();
    EXPECT_GE(busy.ra_utilisation, Regime::kBoundFraction);
    EXPECT_STREQ(busy.bound, "ray accelerator");
    // Every lane on its own never-reused line, DRAM at a trickle: memory bound.
    std::vector<std::vector<uint32_t>> scattered(16 * kWaveSize);
    for (size_t i = 0; i < scattered.size(); ++i)
        for (uint64_t k = 0; k < 8; ++k) scattered[i].push_back(box32((i * 8 + k) * 128));
    TimingConfig slow_dram = full(1, 16);
    slow_dram.dram_bandwidth_gb_per_s = 1.0;
    const Regime memory = simulate(streams_from_rays(scattered), slow_dram).regime();
    EXPECT_STREQ(memory.bound, "memory");
    // One lane, one wave: neither saturated, latency bound.
    const Regime latency =
        simulate(streams_from_rays({{box32(0), box32(4096)}}), single_cu()).regime();
    EXPECT_STREQ(latency.bound, "latency");
}

TEST(TimingFrame, SensitivityBandHoldsTheNominal) {
    const TimingConfig nominal;
    const auto variants = sensitivity_variants(nominal);
    ASSERT_GE(variants.size(), 9u);
    for (const auto& variant : variants) {
        EXPECT_NE(variant.config, nominal) << variant.parameter;
        EXPECT_TRUE(variant.end == "low" || variant.end == "high");
    }
    // The band from re-timing real streams with every variant.
    const auto rays = random_rays(5, 2000, 20, 3000);
    auto culled = rays;
    for (auto& ray : culled) ray.resize((ray.size() + 1) / 2);
    const auto exact_streams = streams_from_rays(rays);
    const auto lod_streams = streams_from_rays(culled, true);
    std::vector<SensitivityResult> results;
    for (const auto& variant : variants)
        results.push_back({variant.parameter, variant.end, variant.value,
                           simulate(exact_streams, variant.config).total_cycles,
                           simulate(lod_streams, variant.config).total_cycles});
    const nlohmann::json band =
        sensitivity_json(simulate(exact_streams, nominal).total_cycles,
                         simulate(lod_streams, nominal).total_cycles, results)["relative_cycles"];
    const double min = band["min"], max = band["max"], mid = band["nominal"];
    EXPECT_LE(min, mid);
    EXPECT_LE(mid, max);
    EXPECT_LT(min, max);  // the parameters matter
    EXPECT_NE(band["min_parameter"], "nominal");
}

// The policy-cost assumption (dither's and coverage's extra LOD-test cycle, 1 nominal) is varied
// over 0..2 for a policy that adds cycles and left at nominal for one that adds none.
TEST(TimingFrame, SensitivityVariesThePolicyCostOfPoliciesThatHaveOne) {
    const TimingConfig nominal;
    std::vector<SensitivityVariant> variants = sensitivity_variants(nominal);
    for (const auto& variant : variants) {
        EXPECT_FALSE(variant.policy_cycles) << variant.parameter;
        EXPECT_EQ(variant_policy_cycles(variant, 1u), 1u) << variant.parameter;
    }
    const size_t before = variants.size();
    add_policy_cycle_variants(variants, nominal);
    ASSERT_EQ(variants.size(), before + 2);
    const SensitivityVariant& low = variants[before];
    const SensitivityVariant& high = variants[before + 1];
    EXPECT_EQ(low.parameter, "lod_policy.extra_test_cycles");
    EXPECT_EQ(low.end, "low");
    EXPECT_EQ(high.end, "high");
    EXPECT_EQ(low.config, nominal);
    EXPECT_EQ(variant_policy_cycles(low, 1u), 0u);
    EXPECT_EQ(variant_policy_cycles(high, 1u), 2u);
    EXPECT_EQ(variant_policy_cycles(high, 0u), 0u) << "paper: nothing to vary";
}

}  // namespace
}  // namespace bvhsim::timing

namespace bvhsim::timing {
namespace {

TEST(TimingFrame, RangeReadsAreMemoryAccessesWithoutRayAcceleratorWork) {
    const uint32_t range = bvh_make_node_pointer(8192 + 64, kRangeReadType);
    const std::vector<uint32_t> traversal = {box32(0), triangle(4096)};
    std::vector<uint32_t> with_range = traversal;
    with_range.push_back(range);
    const TimingReport plain = simulate(streams_from_rays({traversal}), test::single_cu());
    const TimingReport read = simulate(streams_from_rays({with_range}), test::single_cu());
    EXPECT_EQ(read.lane_instructions, plain.lane_instructions);  // not an instruction
    EXPECT_EQ(read.ra_busy_cycles, plain.ra_busy_cycles);
    EXPECT_EQ(read.node_fetches, plain.node_fetches);
    EXPECT_EQ(read.range_reads, 1u);
    EXPECT_EQ(read.cache[0].accesses(), plain.cache[0].accesses() + 1);  // one more line
    EXPECT_EQ(read.cache[4].hits, plain.cache[4].hits + 1);              // cold: from DRAM
    // The wave ends when the read's data is back: ALU work, then DRAM, and no RA step.
    const TimingConfig config = test::single_cu();
    EXPECT_EQ(read.total_cycles,
              plain.total_cycles + config.alu_cycles_per_iteration + config.dram_latency_cycles);
    EXPECT_EQ(read.to_json()["fetches"]["ranges"], 1);
}

}  // namespace
}  // namespace bvhsim::timing
