// bvhsim traverse: drives the traversal with camera or AO rays on a scene and reports node
// instructions per ray and traversal speed per backend and angle, beside Embree (a node-visit
// report; the workload is the one `bvhsim trace record` records).
#include <chrono>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "bvhsim/traversal/embree_tracer.h"
#include "cli_args.h"
#include "ray_workloads.h"

namespace bvhsim::cli {
namespace {

nlohmann::ordered_json report_row(float angle, const std::string& backend,
                                  const WorkloadBatch& batch) {
    const traversal::CounterTotals t = traversal::total(batch.result.counters);
    const double rays = static_cast<double>(std::max<uint64_t>(t.rays, 1));
    std::size_t misses = 0;
    for (const BvhTraversalHit& hit : batch.result.hits) misses += hit.kind == BVH_HIT_NONE;
    return {{"angle", angle},
            {"backend", backend},
            {"rays", t.rays},
            {"box_fetches_per_ray", t.box_fetches / rays},
            {"tri_fetches_per_ray", t.tri_fetches / rays},
            {"proxies_per_ray", t.proxies / rays},
            {"box_fetches", t.box_fetches},
            {"tri_fetches", t.tri_fetches},
            {"stack_overflows", t.stack_overflows},
            {"miss_fraction", static_cast<double>(misses) / rays},
            {"traversal_seconds", batch.seconds},
            {"rays_per_second", t.rays / batch.seconds},
            // the *_fetches keys above count instructions: their correct names (docs/cli.md §2)
            {"box_instructions_per_ray", t.box_fetches / rays},
            {"tri_instructions_per_ray", t.tri_fetches / rays},
            {"box_instructions", t.box_fetches},
            {"tri_instructions", t.tri_fetches}};
}

nlohmann::ordered_json embree_row(float angle, const traversal::EmbreeTracer& embree,
                                  const std::vector<BvhTraversalRay>& rays, unsigned threads) {
    std::vector<traversal::EmbreeHit> hits(rays.size());
    const auto start = std::chrono::steady_clock::now();
    embree.trace(rays, hits, threads);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return {{"angle", angle},
            {"backend", "embree"},
            {"rays", rays.size()},
            {"traversal_seconds", seconds},
            {"rays_per_second", rays.size() / seconds}};
}

void print_table(const nlohmann::ordered_json& out) {
    std::printf("%s: %llu triangles, %s rays\n", out["scene"].get<std::string>().c_str(),
                out["triangles"].get<unsigned long long>(),
                out["rays_kind"].get<std::string>().c_str());
    std::printf("%7s  %-8s %9s %10s %10s %10s %8s %12s\n", "angle", "backend", "rays", "box/ray",
                "tri/ray", "proxy/ray", "misses", "rays/s");
    for (const auto& row : out["results"]) {
        const bool ours = row.contains("box_instructions_per_ray");
        std::printf("%7.1f  %-8s %9llu", row["angle"].get<double>(),
                    row["backend"].get<std::string>().c_str(),
                    row["rays"].get<unsigned long long>());
        if (ours)
            std::printf(" %10.4f %10.4f %10.4f %8.4f",
                        row["box_instructions_per_ray"].get<double>(),
                        row["tri_instructions_per_ray"].get<double>(),
                        row["proxies_per_ray"].get<double>(), row["miss_fraction"].get<double>());
        else
            std::printf(" %10s %10s %10s %8s", "-", "-", "-", "-");
        std::printf(" %12.0f\n", row["rays_per_second"].get<double>());
    }
}

}  // namespace

int run_traverse(Args args) {
    OptionParser options("traverse", "[--scene S] [--rays ao|camera] [--angles T,T,...] [options]");
    add_workload_options(options);
    options
        .value("angles", "T[,T...]", "LOD cone half-angles in degrees, one run each",
               "0,5,10,20,30,45")
        .value("backends", "B[,B...]", "backends to compare: cpu, opencl (default: --backend)")
        .flag("embree", "also time Embree 3 (rtcIntersect1 / rtcOccluded1) on the same rays")
        .flag("json", "print JSON instead of a table");
    if (!options.parse(args)) return 0;
    if (options.has("angle"))
        throw UsageError("bvhsim traverse takes --angles (a list), not --angle");
    Workload workload = parse_workload(options);
    const auto angles = parse_number_list(options.get("angles"), "angles");
    for (float angle : angles) traversal::check_policy({angle, 0.0f, {}});
    const std::vector<std::string> backends =
        options.has("backends") ? options.get_list("backends") : split_list(workload.backend);
    for (const auto& name : backends)
        traversal::make_backend(name, workload.threads);  // fail early

    const PreparedScene prepared = prepare_scene(workload.scene, workload.view, workload.aspect(),
                                                 workload.format, workload.accept.reads_coverage());
    std::unique_ptr<traversal::EmbreeTracer> embree;
    if (options.flag_set("embree"))
        embree = std::make_unique<traversal::EmbreeTracer>(prepared.scene);
    nlohmann::ordered_json out = {
        {"scene", workload.scene},          {"triangles", prepared.scene.triangle_count()},
        {"rays_kind", workload.rays},       {"workload", workload_json(workload)},
        {"view", view_json(prepared.view)}, {"results", nlohmann::json::array()}};
    for (float angle : angles) {
        workload.angle_degrees = angle;
        std::vector<BvhTraversalRay> measured_rays;
        for (const auto& name : backends) {
            workload.backend = name;
            // The last batch of the workload is the measured one: AO rays, or camera rays.
            run_workload(workload, prepared, {}, [&](const WorkloadBatch& batch) {
                if (batch.ray_type != workload.rays) return;
                out["results"].push_back(report_row(angle, name, batch));
                measured_rays.assign(batch.rays.begin(), batch.rays.end());
            });
        }
        if (embree)
            out["results"].push_back(embree_row(angle, *embree, measured_rays, workload.threads));
    }
    return print_report(options, out, print_table);
}

}  // namespace bvhsim::cli
