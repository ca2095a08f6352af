// The timing model: simulated lane instructions per second on one core, on the instruction
// streams of the loft's AO rays (exact and at T = 30 degrees).
#include <benchmark/benchmark.h>

#include "bench_fixtures.h"
#include "bvhsim/timing/simulate.h"
#include "bvhsim/traversal/traversal_backend.h"

namespace bvhsim::bench {
namespace {

const timing::InstructionStreams& ao_streams(float degrees) {
    static std::map<float, timing::InstructionStreams> cache;
    auto& streams = cache[degrees];
    if (!streams.offsets.empty()) return streams;
    const BenchScene& s = bench_scene("loft");
    const auto rays = with_angle(s.ao, degrees);
    traversal::TraversalOptions options;
    options.record_streams = true;
    traversal::TraversalResult result;
    traversal::make_backend("cpu")->trace({s.build.image.words, BVH_NODE_BOX32}, rays, options,
                                          result);
    streams.offsets = result.stream_offsets;
    streams.node_pointers = result.stream_pointers;
    streams.lod = degrees > 0.0f;
    return streams;
}

// `gpu_scale`: the default "auto" sizes the GPU to the bench scene's rays (a few CUs); 1 runs the
// same streams on all 72 CUs and 1152 wave slots, whose rows and cache sets outgrow the host's
// caches as a 1080p frame's do.
void timing_model(benchmark::State& state, float degrees, double gpu_scale) {
    const auto& streams = ao_streams(degrees);
    timing::TimingConfig config;
    config.gpu_scale = gpu_scale;
    uint64_t lanes = 0;
    for (auto _ : state) {
        const timing::TimingReport report = timing::simulate(streams, config);
        lanes = report.lane_instructions;
        benchmark::DoNotOptimize(report.total_cycles);
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * lanes));
    state.counters["lane_instructions"] = static_cast<double>(lanes);
}
BENCHMARK_CAPTURE(timing_model, ao, 0.0f, timing::kGpuScaleAuto)
    ->Name("TimingModel/loft/ao")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(timing_model, ao_lod30, 30.0f, timing::kGpuScaleAuto)
    ->Name("TimingModel/loft/ao_lod30")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(timing_model, ao_lod30_full_gpu, 30.0f, 1.0)
    ->Name("TimingModel/loft/ao_lod30_full_gpu")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace bvhsim::bench
