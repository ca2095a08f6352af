// Functional warming (warm_lines, concatenate, FrameSimulator::warm, CacheHierarchy::warm_shared)
// and the sensitivity band's parameters.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "bvhsim/timing/sensitivity.h"
#include "timing_test_util.h"

namespace bvhsim::timing {
namespace {

using test::random_rays;
using test::single_cu;

TimingReport one_dispatch(const InstructionStreams& streams, const InstructionStreams* warm,
                          const TimingConfig& config) {
    FrameSimulator frame(config, ray_count(streams));
    frame.begin_dispatch(streams.lod, streams.base_address);
    if (warm) frame.warm(warm->offsets, warm->node_pointers);
    frame.append(streams);
    return frame.end_dispatch();
}

// Warmed lines are found by the rays that follow; the warming itself costs no cycle and
// counts no access.
TEST(FunctionalWarming, WarmedLinesHitAndTheWarmingIsNotCounted) {
    const InstructionStreams streams = streams_from_rays(random_rays(3, 256, 12, 200));
    const TimingConfig config = single_cu(4);
    const TimingReport cold = one_dispatch(streams, nullptr, config);
    const TimingReport warm = one_dispatch(streams, &streams, config);
    EXPECT_EQ(warm.lane_instructions, cold.lane_instructions);
    EXPECT_EQ(warm.cache[0].accesses(), cold.cache[0].accesses());
    EXPECT_EQ(warm.node_fetches, cold.node_fetches);
    EXPECT_GT(cold.cache[static_cast<int>(MemoryLevel::kDram)].hits, 0u);
    // 200 nodes fit every level: after the warm-up nothing goes to DRAM.
    EXPECT_EQ(warm.cache[static_cast<int>(MemoryLevel::kDram)].hits, 0u);
    EXPECT_LT(warm.total_cycles, cold.total_cycles);
}

// A block warms when the first wave after it starts: warming after every ray of the dispatch
// changes nothing the dispatch's waves see.
TEST(FunctionalWarming, ABlockAfterTheLastRayChangesNoCycle) {
    const InstructionStreams streams = streams_from_rays(random_rays(5, 512, 10, 400));
    TimingConfig config = single_cu(8);
    FrameSimulator frame(config, ray_count(streams));
    frame.begin_dispatch(false);
    frame.append(streams);
    frame.warm(streams.offsets, streams.node_pointers);
    EXPECT_EQ(frame.end_dispatch().to_json().dump(),
              one_dispatch(streams, nullptr, config).to_json().dump());
}

using test::box32;
using test::triangle;

// Lines in the order of their last uses, each once; a node's lines in address order.
TEST(WarmLines, EachLineOnceAtItsLastUse) {
    const InstructionStreams streams = streams_from_rays(
        {{box32(0), triangle(128)}, {box32(256), box32(0)}, {triangle(384)}, {box32(576)}});
    const WarmLines warm = warm_lines(streams.offsets, streams.node_pointers);
    EXPECT_EQ(warm.lines, (std::vector<uint32_t>{1, 2, 0, 3, 4, 5}));
}

// A run split anywhere (mid-wave, mid-band) and joined gives the run's lines: a warm-up traced
// in pieces warms as one.
TEST(WarmLines, ARunSplitAnywhereJoinsIntoTheRun) {
    const InstructionStreams all = streams_from_rays(random_rays(11, 300, 12, 500));
    const WarmLines whole = warm_lines(all.offsets, all.node_pointers);
    const std::span<const uint64_t> offsets(all.offsets);
    for (size_t split : {0, 1, 17, 150, 299, 300}) {
        const auto head = warm_lines(offsets.first(split + 1),
                                     std::span(all.node_pointers).first(all.offsets[split]));
        const auto tail = warm_lines(offsets.subspan(split),
                                     std::span(all.node_pointers).subspan(all.offsets[split]));
        EXPECT_EQ(concatenate(head, tail).lines, whole.lines) << split;
    }
}

// Warming fills L2 and the Infinity Cache only: the next access of a warmed line misses the
// CU's L0 and its array's GL1 and is served by L2; the one after hits L0.
TEST(WarmLines, OnlyTheSharedLevelsAreWarmed) {
    TimingConfig config;
    config.compute_units = 2;
    CacheHierarchy caches(config);
    caches.warm_shared(7, 0);
    EXPECT_EQ(caches.access(1, 7, 1000).level, MemoryLevel::kL2);
    EXPECT_EQ(caches.access(1, 7, 2000).level, MemoryLevel::kL0);
    EXPECT_EQ(caches.stats(MemoryLevel::kL2).hits, 1u);  // the warming itself counts nothing
    EXPECT_EQ(caches.stats(MemoryLevel::kInfinityCache).accesses(), 0u);
}

TEST(FunctionalWarming, NeedsAnOpenDispatch) {
    const InstructionStreams streams = streams_from_rays(random_rays(1, 32, 4, 40));
    FrameSimulator frame(single_cu(1), 32);
    EXPECT_THROW(frame.warm(streams.offsets, streams.node_pointers), std::logic_error);
}

// Every parameter the README tags [A] or [I] and the issue list names is varied.
TEST(SensitivityBand, VariesEveryAssumedParameter) {
    const TimingConfig nominal;
    std::set<std::string> names;
    for (const auto& variant : sensitivity_variants(nominal)) {
        EXPECT_NE(variant.config, nominal) << variant.parameter;
        EXPECT_NO_THROW(variant.config.validate()) << variant.parameter;
        names.insert(variant.parameter);
    }
    for (const char* name :
         {"gpu.waves_per_cu", "shader.alu_cycles_per_iteration", "ray_accelerator.box_latency",
          "ray_accelerator.triangle_latency", "memory.l0_lines_per_cycle", "gpu.wave_distribution",
          "memory.l0.ways", "memory.l1.ways", "memory.l2.ways", "memory.infinity_cache.ways",
          "memory.infinity_cache.size_bytes", "memory.dram.latency",
          "memory.warm_across_dispatches"})
        EXPECT_TRUE(names.count(name)) << name;
}

// The band holds its nominal value, and the new parameters move it on a memory-bound frame.
TEST(SensitivityBand, ContainsTheNominalValue) {
    TimingConfig nominal;
    nominal.compute_units = 4;
    nominal.l2.size_bytes = 64 * 1024;
    nominal.infinity_cache.size_bytes = 64ull * 1024 * 1024;
    const auto rays = random_rays(7, 4000, 16, 60000);
    auto culled = rays;
    for (auto& ray : culled) ray.resize((ray.size() + 1) / 2);
    const auto exact = streams_from_rays(rays);
    const auto lod = streams_from_rays(culled, true);
    std::vector<SensitivityResult> results;
    for (const auto& v : sensitivity_variants(nominal))
        results.push_back({v.parameter, v.end, v.value, simulate(exact, v.config).total_cycles,
                           simulate(lod, v.config).total_cycles});
    const nlohmann::json band =
        sensitivity_json(simulate(exact, nominal).total_cycles, simulate(lod, nominal).total_cycles,
                         results)["relative_cycles"];
    EXPECT_LE(band["min"].get<double>(), band["nominal"].get<double>());
    EXPECT_GE(band["max"].get<double>(), band["nominal"].get<double>());
    bool dram_moves = false;
    for (const auto& r : results)
        if (r.parameter == "memory.dram.latency")
            dram_moves = dram_moves || r.cycles_exact != simulate(exact, nominal).total_cycles;
    EXPECT_TRUE(dram_moves);
}

}  // namespace
}  // namespace bvhsim::timing
