// BVH build: triangles per second, beside Embree's own scene build on the same triangles.
#include <benchmark/benchmark.h>

#include "bench_fixtures.h"
#include "bvhsim/bvh/embree_reference.h"
#include "bvhsim/scene/builtin_scenes.h"

namespace bvhsim::bench {
namespace {

const scene::Scene& loft() {
    static const scene::Scene scene = scene::make_loft_scene();
    return scene;
}

void bvh_build(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(bvh::build_bvh(loft()).image.words.data());
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * loft().triangle_count()));
}
BENCHMARK(bvh_build)
    ->Name("BvhBuild/bvhsim/loft")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

void embree_build(benchmark::State& state) {
    bvh::EmbreeOptions options;
    options.reference_builder = false;
    for (auto _ : state) {
        const auto report = bvh::run_embree_reference(loft(), options);
        state.SetIterationTime(report.scene_build_seconds);
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * loft().triangle_count()));
}
BENCHMARK(embree_build)
    ->Name("BvhBuild/embree/loft")
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->MinTime(2.0);

}  // namespace
}  // namespace bvhsim::bench
