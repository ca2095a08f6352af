// Trace write, read and replay: instructions per second (traces/FORMAT.md).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "bench_fixtures.h"
#include "bvhsim/traces/trace_reader.h"
#include "bvhsim/traces/trace_replay.h"
#include "bvhsim/traces/trace_writer.h"
#include "bvhsim/traversal/traversal_backend.h"

namespace bvhsim::bench {
namespace {

struct Recorded {
    std::vector<BvhTraversalRay> rays;
    traversal::TraversalResult result;
    std::string path;
};

const Recorded& recorded() {
    static Recorded r;
    if (!r.rays.empty()) return r;
    const BenchScene& s = bench_scene("loft");
    r.rays = with_angle(s.ao, 30.0f);
    r.rays.insert(r.rays.end(), s.camera.begin(), s.camera.end());
    traversal::TraversalOptions options;
    options.record_streams = true;
    traversal::make_backend("cpu")->trace({s.build.image.words, BVH_NODE_BOX32}, r.rays, options,
                                          r.result);
    r.path = (std::filesystem::temp_directory_path() / "bvhsim_bench.trace").string();
    return r;
}

void write_trace(const std::string& path) {
    const Recorded& r = recorded();
    traces::TraceSettings settings;
    settings.image = bench_scene("loft").build.image.words;
    traces::TraceWriter writer(path, settings);
    writer.write_batch("mixed", 0, r.rays, r.result);
    writer.finish();
}

void instructions(benchmark::State& state) {
    state.SetItemsProcessed(
        static_cast<int64_t>(state.iterations() * recorded().result.stream_pointers.size()));
    state.counters["bytes_per_instruction"] =
        static_cast<double>(std::filesystem::file_size(recorded().path)) /
        recorded().result.stream_pointers.size();
}

void trace_write(benchmark::State& state) {
    for (auto _ : state) write_trace(recorded().path);
    instructions(state);
}
BENCHMARK(trace_write)->Name("Trace/write")->Unit(benchmark::kMillisecond)->UseRealTime();

void trace_read(benchmark::State& state) {
    write_trace(recorded().path);
    for (auto _ : state) {
        traces::TraceReader reader(recorded().path);
        traces::TraceBlock block;
        while (reader.next(block)) benchmark::DoNotOptimize(block.stream_pointers.data());
    }
    instructions(state);
}
BENCHMARK(trace_read)->Name("Trace/read")->Unit(benchmark::kMillisecond)->UseRealTime();

void trace_replay(benchmark::State& state) {
    write_trace(recorded().path);
    for (auto _ : state) {
        traces::TraceReader reader(recorded().path);
        const auto report = traces::replay_trace(reader, bench_scene("loft").build.image.words);
        if (!report.ok()) state.SkipWithError("replay mismatch");
    }
    instructions(state);
}
BENCHMARK(trace_replay)->Name("Trace/replay")->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace bvhsim::bench
