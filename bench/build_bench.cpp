// BVH build: triangles per second, beside Embree's own scene build on the same triangles, on the
// loft and on the city (10 M triangles).
#include <benchmark/benchmark.h>

#include "bench_fixtures.h"
#include "bvhsim/bvh/embree_reference.h"
#include "bvhsim/scene/builtin_scenes.h"

namespace bvhsim::bench {
namespace {

const scene::Scene& scene_named(const std::string& name) {
    if (name == "loft") {  // without the fixture's rays: the build alone
        static const scene::Scene scene = scene::make_loft_scene();
        return scene;
    }
    return bench_scene(name).scene;
}

void bvh_build(benchmark::State& state, std::string name) {
    const scene::Scene& scene = scene_named(name);
    for (auto _ : state) benchmark::DoNotOptimize(bvh::build_bvh(scene).image.words.data());
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * scene.triangle_count()));
}

void embree_build(benchmark::State& state, std::string name) {
    const scene::Scene& scene = scene_named(name);
    bvh::EmbreeOptions options;
    options.reference_builder = false;
    for (auto _ : state) {
        const auto report = bvh::run_embree_reference(scene, options);
        state.SetIterationTime(report.scene_build_seconds);
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * scene.triangle_count()));
}

int register_all() {
    for (const std::string name : {"loft", "city"}) {
        benchmark::RegisterBenchmark(("BvhBuild/bvhsim/" + name).c_str(), bvh_build, name)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime()
            ->MinTime(2.0);
        benchmark::RegisterBenchmark(("BvhBuild/embree/" + name).c_str(), embree_build, name)
            ->Unit(benchmark::kMillisecond)
            ->UseManualTime()
            ->MinTime(2.0);
    }
    return 0;
}
const int kRegistered = register_all();

}  // namespace
}  // namespace bvhsim::bench
