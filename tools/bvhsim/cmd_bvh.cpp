// bvhsim bvh --scene S [--json] [--threads N] [--bvh-format F ...]: builds the BVH of a scene in
// the node formats asked for, validates the node memory image and prints its statistics beside
// Embree's (docs/cli.md; the JSON keys nodes.box32, nodes.triangle, depth.max, sah_cost, bytes,
// build_seconds are a stable contract).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

#include <nlohmann/json.hpp>

#include "bvh_format_options.h"
#include "bvhsim/bvh/build_bvh.h"
#include "bvhsim/bvh/bvh_statistics.h"
#include "bvhsim/bvh/bvh_validator.h"
#include "bvhsim/bvh/embree_reference.h"
#include "bvhsim/scene/fingerprint.h"
#include "bvhsim/scene/scene_source.h"
#include "cli_args.h"

namespace bvhsim::cli {

namespace {

struct BvhRun {
    std::string scene_name;
    std::size_t triangles = 0;
    double scene_seconds = 0.0;
    int threads = 1;
    bvh::BvhBuild build;
    bvh::BvhStatistics stats;
    std::string fingerprint;
    bool embree = false;
    bvh::EmbreeReport embree_report;
    bool coverage_table = false;
};

void progress(const char* stage) {
    if (isatty(STDERR_FILENO)) std::fprintf(stderr, "bvhsim bvh: %s...\n", stage);
}

nlohmann::json to_json(const BvhRun& run, const bvh::SahConstants& sah) {
    nlohmann::json out = {
        {"scene", run.scene_name},
        {"triangles", run.triangles},
        {"scene_seconds", run.scene_seconds},
        {"threads", run.threads},
        {"bvh_format", bvh::format_name(run.build.image.format)},
        {"nodes",
         {{"box32", run.stats.box32_nodes},
          {"box16", run.stats.box16_nodes},
          {"triangle", run.stats.triangle_nodes},
          {"paired", run.stats.paired_nodes}}},
        {"depth", {{"max", run.stats.max_depth}, {"mean", run.stats.mean_leaf_depth}}},
        {"sah_cost", run.stats.sah_cost},
        {"sah_constants", {{"traversal", sah.traversal}, {"triangle", sah.triangle}}},
        {"bytes", run.stats.bytes},
        {"node_bytes", run.stats.node_bytes},
        {"range_bytes", run.stats.range_bytes},
        {"bytes_per_triangle", run.stats.bytes_per_triangle},
        {"range_bytes_per_triangle", run.stats.range_bytes_per_triangle},
        {"build_seconds", run.build.build_seconds},
        {"binary_build_seconds", run.build.binary_seconds},
        {"encode_seconds", run.build.encode_seconds},
        {"triangles_per_second", run.triangles / std::max(run.build.build_seconds, 1e-9)},
        {"fingerprint", run.fingerprint},
        {"valid", true},
        {"coverage_table", nullptr},
    };
    if (run.coverage_table)
        out["coverage_table"] = {{"bytes", run.build.image.coverage.size() * 4},
                                 {"seconds", run.build.coverage_seconds}};
    if (run.embree) {
        const bvh::EmbreeReport& e = run.embree_report;
        out["embree"] = {{"build_seconds", e.scene_build_seconds},
                         {"commit_seconds", e.scene_commit_seconds},
                         {"builder_seconds", e.builder_seconds},
                         {"builder_sah_cost", e.builder_sah_cost},
                         {"builder_inner_nodes", e.builder_inner_nodes},
                         {"builder_leaves", e.builder_leaves},
                         {"sah_ratio", run.stats.sah_cost / e.builder_sah_cost}};
    }
    return out;
}

void print_text(const BvhRun& run, const bvh::SahConstants& sah) {
    const bvh::BvhStatistics& s = run.stats;
    std::printf("scene        %s: %zu triangles (loaded in %.3f s)\n", run.scene_name.c_str(),
                run.triangles, run.scene_seconds);
    std::printf("format       %s\n", bvh::format_name(run.build.image.format).c_str());
    std::printf("nodes        box32 %llu, box16 %llu, triangle %llu (%llu of them pairs)\n",
                static_cast<unsigned long long>(s.box32_nodes),
                static_cast<unsigned long long>(s.box16_nodes),
                static_cast<unsigned long long>(s.triangle_nodes),
                static_cast<unsigned long long>(s.paired_nodes));
    std::printf("depth        max %u, mean over leaves %.2f\n", s.max_depth, s.mean_leaf_depth);
    std::printf("sah cost     %.4f (C_trav %g, C_tri %g)\n", s.sah_cost, sah.traversal,
                sah.triangle);
    std::printf("node memory  %llu bytes: nodes %.2f bytes per triangle, range records %.2f\n",
                static_cast<unsigned long long>(s.bytes), s.bytes_per_triangle,
                s.range_bytes_per_triangle);
    std::printf(
        "build        %.3f s (binned SAH %.3f s + encode %.3f s) on %d threads, %.2f M "
        "triangles/s\n",
        run.build.build_seconds, run.build.binary_seconds, run.build.encode_seconds, run.threads,
        run.triangles / std::max(run.build.build_seconds, 1e-9) * 1e-6);
    if (run.coverage_table)
        std::printf("coverage     %.3f s: %llu bytes beside the nodes (LOD policy coverage)\n",
                    run.build.coverage_seconds,
                    static_cast<unsigned long long>(run.build.image.coverage.size() * 4));
    else
        std::printf("coverage     not built (--coverage-table: the coverage LOD policy's)\n");
    std::printf("fingerprint  %s\n", run.fingerprint.c_str());
    std::printf("validation   ok\n");
    if (!run.embree) return;
    const bvh::EmbreeReport& e = run.embree_report;
    std::printf(
        "embree       scene build %.3f s (commit %.3f s); rtcBuildBVH %.3f s, SAH %.4f "
        "(ours / embree = %.3f)\n",
        e.scene_build_seconds, e.scene_commit_seconds, e.builder_seconds, e.builder_sah_cost,
        s.sah_cost / e.builder_sah_cost);
}

}  // namespace

int run_bvh(Args args) {
    OptionParser options("bvh",
                         "--scene S [--json] [--threads N] [--bins B] [--no-embree] "
                         "[--coverage-table] [--bvh-format radv|amdvlk]");
    options.value("scene", "S", "a built-in scene name (bvhsim scenes) or a .gltf/.glb file")
        .value("threads", "N", "builder threads, 0 = all hardware threads", "0")
        .value("bins", "B", "SAH bins per axis (2..64)", "16")
        .flag("no-embree", "skip the Embree reference builds")
        .flag("coverage-table",
              "also build (and validate) the coverage table the coverage LOD policy reads "
              "(docs/bvh_formats.md \"Coverage table\")")
        .flag("json", "print one JSON object");
    add_bvh_format_options(options);
    if (!options.parse(args)) return 0;
    if (!options.has("scene")) throw UsageError("--scene is required (see bvhsim bvh --help)");
    const long long threads = options.get_int_in("threads", 0, 1024);
    const long long bins = options.get_int_in("bins", 2, 64);

    BvhRun run;
    progress("loading the scene");
    auto start = std::chrono::steady_clock::now();
    const scene::Scene scene = scene::load_scene(options.get("scene"));
    run.scene_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run.scene_name = scene.name;
    run.triangles = scene.triangle_count();

    bvh::BuildConfig config;
    config.threads = static_cast<int>(threads);
    config.bins = static_cast<int>(bins);
    config.format = bvh_format_from(options);
    config.coverage_table = run.coverage_table = options.flag_set("coverage-table");
    run.threads = threads > 0 ? static_cast<int>(threads)
                              : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    progress("building the BVH");
    run.build = bvh::build_bvh(scene, config);
    progress("validating the node memory image");
    bvh::check_node_image(run.build.image, &scene);
    const bvh::SahConstants sah;
    run.stats = bvh::measure_bvh(run.build.image.words, sah, run.build.image.range_table_offset);
    run.fingerprint = scene::fingerprint_hex(bvh::image_fingerprint(run.build.image.words));
    if (!options.flag_set("no-embree")) {
        progress("running Embree");
        bvh::EmbreeOptions embree;
        embree.threads = static_cast<int>(threads);
        run.embree_report = bvh::run_embree_reference(scene, embree, sah);
        run.embree = true;
    }
    if (options.flag_set("json"))
        std::cout << to_json(run, sah).dump(2) << '\n';
    else
        print_text(run, sah);
    return 0;
}

}  // namespace bvhsim::cli
