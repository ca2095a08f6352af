// Traversal, same rays and triangles, side by side in one run: the cpu backend and Embree 3
// (rtcIntersect1 / rtcOccluded1) at one thread and at all cores, and the opencl backend on
// PoCL, for camera and AO rays on the loft, the large scene (city) and the dense default scene
// (courtyard).
#include <benchmark/benchmark.h>

#include <thread>

#include "bench_fixtures.h"
#include "bvhsim/traversal/embree_tracer.h"
#include "bvhsim/traversal/traversal_backend.h"

namespace bvhsim::bench {
namespace {

const std::vector<BvhTraversalRay>& rays_of(const BenchScene& s, const std::string& kind) {
    static std::map<std::string, std::vector<BvhTraversalRay>> lod_rays;
    if (kind == "camera") return s.camera;
    if (kind == "ao") return s.ao;
    auto& cached = lod_rays[kind + "@" + s.scene.name];
    if (cached.empty()) cached = with_angle(s.ao, 30.0f);  // "ao_lod30"
    return cached;
}

void counters(benchmark::State& state, const traversal::TraversalResult& result, size_t rays) {
    const auto t = traversal::total(result.counters);
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * rays));
    state.counters["box_per_ray"] = static_cast<double>(t.box_fetches) / rays;
    state.counters["tri_per_ray"] = static_cast<double>(t.tri_fetches) / rays;
    state.counters["proxies_per_ray"] = static_cast<double>(t.proxies) / rays;
    state.counters["rays"] = static_cast<double>(rays);
}

void bvhsim_traversal(benchmark::State& state, std::string scene, std::string kind,
                      std::string backend, unsigned threads) {
    const BenchScene& s = bench_scene(scene);
    const auto& rays = rays_of(s, kind);
    std::unique_ptr<traversal::TraversalBackend> b;
    try {
        b = traversal::make_backend(backend, threads);
    } catch (const std::exception& error) {
        state.SkipWithError(error.what());
        return;
    }
    traversal::TraversalResult result;
    b->trace({s.build.image.words, BVH_NODE_BOX32}, rays, {},
             result);  // warm: upload, build kernels
    for (auto _ : state) b->trace({s.build.image.words, BVH_NODE_BOX32}, rays, {}, result);
    counters(state, result, rays.size());
}

void embree_traversal(benchmark::State& state, std::string scene, std::string kind,
                      unsigned threads) {
    const BenchScene& s = bench_scene(scene);
    static std::map<std::string, std::unique_ptr<traversal::EmbreeTracer>> tracers;
    auto& tracer = tracers[scene];
    if (!tracer) tracer = std::make_unique<traversal::EmbreeTracer>(s.scene);
    const auto& rays = rays_of(s, kind);
    std::vector<traversal::EmbreeHit> hits(rays.size());
    for (auto _ : state) tracer->trace(rays, hits, threads);
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * rays.size()));
    state.counters["rays"] = static_cast<double>(rays.size());
}

int register_all() {
    const unsigned all = std::max(1u, std::thread::hardware_concurrency());
    for (const std::string scene : {"loft", "city", "courtyard"}) {
        for (const std::string kind : {"camera", "ao", "ao_lod30"}) {
            for (unsigned threads : {1u, all}) {
                const std::string t = std::to_string(threads == all ? 0 : threads);
                const std::string suffix =
                    scene + "/" + kind + "/threads:" + (threads == all ? "all" : "1");
                benchmark::RegisterBenchmark(("Traversal/cpu/" + suffix).c_str(), bvhsim_traversal,
                                             scene, kind, "cpu", threads)
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime()
                    ->MinTime(0.5);
                if (kind != "ao_lod30")
                    benchmark::RegisterBenchmark(("Traversal/embree/" + suffix).c_str(),
                                                 embree_traversal, scene, kind, threads)
                        ->Unit(benchmark::kMillisecond)
                        ->UseRealTime()
                        ->MinTime(0.5);
            }
            benchmark::RegisterBenchmark(
                ("Traversal/opencl/" + scene + "/" + kind + "/threads:all").c_str(),
                bvhsim_traversal, scene, kind, "opencl", 0u)
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime()
                ->MinTime(0.5);
        }
    }
    return 0;
}
const int kRegistered = register_all();

}  // namespace
}  // namespace bvhsim::bench
