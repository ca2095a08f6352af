// BVH build: triangles per second, beside Embree's own scene build on the same triangles, on the
// loft and on the city (10 M triangles).
#include <benchmark/benchmark.h>

#include <chrono>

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

// Both sides are timed alike (manual time, every hardware thread): from the start of the build
// to the finished structure, and neither includes freeing it (Embree's rtcReleaseScene and the
// release of its device are outside its scene_build_seconds, so the bvhsim build is destroyed
// outside its timed span too). Scene generation is outside both. bvhsim starts its threads
// inside the build; Embree's thread pool is started by rtcNewDevice, outside its time.
void bvh_build(benchmark::State& state, std::string name) {
    const scene::Scene& scene = scene_named(name);
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        bvh::BvhBuild build = bvh::build_bvh(scene);
        const auto stop = std::chrono::steady_clock::now();
        benchmark::DoNotOptimize(build.image.words.data());
        state.SetIterationTime(std::chrono::duration<double>(stop - start).count());
    }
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
            ->UseManualTime()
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
