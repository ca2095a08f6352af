// bvhsim trace record | info | replay (traces/FORMAT.md, docs/cli.md; traces/FORMAT.md).
#include <cstdio>
#include <functional>
#include <iostream>

#include <nlohmann/json.hpp>

#include "bvh_format_options.h"
#include "bvhsim/render/ray_tracer.h"
#include "bvhsim/render/render_report.h"
#include "bvhsim/scene/fingerprint.h"
#include "bvhsim/timing/simulate.h"
#include "bvhsim/traces/trace_reader.h"
#include "bvhsim/traces/trace_replay.h"
#include "bvhsim/traces/trace_summary.h"
#include "bvhsim/traces/trace_writer.h"
#include "cli_args.h"
#include "ray_workloads.h"
#include "render_session.h"
#include "scene_setup.h"
#include "timing_setup.h"

namespace bvhsim::cli {
namespace {

void report_written(const traces::TraceWriter& writer, const std::string& out) {
    std::fprintf(stderr, "bvhsim trace record: %llu rays, %llu instructions, %llu bytes -> %s\n",
                 static_cast<unsigned long long>(writer.totals().rays),
                 static_cast<unsigned long long>(writer.totals().instructions),
                 static_cast<unsigned long long>(writer.bytes_written()), out.c_str());
}

// A render's batches (--mode ao|pt): every ray type and bounce the renderer traces, through its
// batch observer (render::RenderContext::on_batch).
void record_render(const Workload& workload, const std::string& mode, const OptionParser& options,
                   traces::TraceSettings& settings, const std::string& out) {
    render::RenderSettings render_settings = workload_render_settings(workload, options);
    auto session = open_render_session(workload.scene, workload.backend, workload.threads, false,
                                       workload.view, workload.aspect(), workload.format,
                                       workload.accept.reads_coverage());
    render_settings.ao_length = workload.ao_length.value_or(0.1f * session->prepared.size);
    settings.image = session->prepared.build.image.words;
    settings.settings["triangles"] = session->prepared.scene.triangle_count();
    settings.settings["view"] = view_json(session->prepared.view);
    settings.settings["render"] = {
        {"mode", mode}, {"spp", render_settings.spp}, {"max_bounces", render_settings.max_bounces}};
    traces::TraceWriter writer(out, settings);
    session->context.on_batch = [&](render::RayType type, int bounce,
                                    std::span<const BvhTraversalRay> rays,
                                    const traversal::TraversalResult& result) {
        std::vector<traces::RangeRead> reads;
        if (render::shades_hits(type))
            for (size_t i = 0; i < result.hits.size(); ++i)
                if (result.hits[i].kind == BVH_HIT_PROXY)
                    reads.push_back(
                        {static_cast<uint32_t>(i),
                         render::range_read_pointer(
                             result.hits[i], session->prepared.build.image.range_table_offset)});
        writer.write_batch(render::ray_type_name(type), static_cast<uint32_t>(bounce), rays, result,
                           reads);
    };
    render::render(session->context, render_settings, [](int, int) {});
    writer.finish();
    report_written(writer, out);
}

int run_record(Args args) {
    OptionParser options("trace record",
                         "--out FILE [--scene S] [--mode ao|pt | workload options]");
    options.value("out", "FILE", "the trace to write")
        .flag("embed-image", "store the node memory image in the trace")
        .value("mode", "ao|pt",
               "record a render's batches (every ray type and bounce) instead of the workload")
        .value("spp", "N", "with --mode: samples per pixel", "1")
        .value("max-bounces", "N", "with --mode pt: path vertices after the camera hit", "4");
    add_workload_options(options);
    if (!options.parse(args)) return 0;
    if (!options.has("out")) throw UsageError("--out is required (see bvhsim trace record --help)");
    const Workload workload = parse_workload(options);
    traces::TraceSettings settings;
    settings.embed_image = options.flag_set("embed-image");
    settings.options.record_streams = true;
    settings.settings = {{"generator", "bvhsim trace record"},
                         {"bvh_format", bvh::format_name(workload.format)},
                         {"workload", workload_json(workload)}};
    if (options.has("mode")) {
        record_render(workload, options.get("mode"), options, settings, options.get("out"));
        return 0;
    }
    const PreparedScene prepared = prepare_scene(workload.scene, workload.view, workload.aspect(),
                                                 workload.format, workload.accept.reads_coverage());
    settings.image = prepared.build.image.words;
    settings.settings["triangles"] = prepared.scene.triangle_count();
    settings.settings["view"] = view_json(prepared.view);
    traces::TraceWriter writer(options.get("out"), settings);
    run_workload(workload, prepared, settings.options, [&](const WorkloadBatch& batch) {
        writer.write_batch(batch.ray_type, batch.bounce, batch.rays, batch.result);
    });
    writer.finish();
    report_written(writer, options.get("out"));
    return 0;
}

int run_info(Args args) {
    OptionParser options("trace info", "FILE [--json]");
    options.flag("json", "print JSON");
    if (args.empty() || args[0].starts_with("--")) {
        if (!options.parse(args)) return 0;
        throw UsageError("a trace file is required (see bvhsim trace info --help)");
    }
    if (!options.parse(args.subspan(1))) return 0;
    traces::TraceReader reader{std::string(args[0])};
    const auto info = traces::trace_summary(reader);
    if (options.flag_set("json")) {
        std::cout << info.dump(2) << '\n';
        return 0;
    }
    for (const auto& [key, value] : info.items())
        std::cout << key << std::string(key.size() < 22 ? 22 - key.size() : 1, ' ') << value.dump()
                  << '\n';
    return 0;
}

int run_replay(Args args) {
    OptionParser options("trace replay", "FILE [--scene S] [--json]");
    options
        .value("scene", "S",
               "rebuild the node image from this scene (default: the embedded image, else the "
               "recorded scene)")
        .value("threads", "N", "replay threads (0 = all cores)", "0")
        .flag("timing",
              "feed the replayed streams to the timing model (its report under \"timing\")")
        .value("ray-type", "TYPE",
               "with --timing: the rays to time (ao, camera, shadow, bounce or all)", "all")
        .flag("json", "print JSON");
    add_timing_options(options, false);
    if (args.empty() || args[0].starts_with("--")) {
        if (!options.parse(args)) return 0;
        throw UsageError("a trace file is required (see bvhsim trace replay --help)");
    }
    if (!options.parse(args.subspan(1))) return 0;
    const auto timing_config = timing_from(options);
    traces::TraceReader reader{std::string(args[0])};
    bvh::NodeWords rebuilt;
    std::span<const uint32_t> image;
    if (!options.has("scene") && reader.image()) {
        image = *reader.image();
    } else {
        const std::string scene =
            options.has("scene")
                ? options.get("scene")
                : reader.settings().value("/workload/scene"_json_pointer, std::string());
        if (scene.empty())
            throw UsageError("the trace names no scene and embeds no image: give --scene");
        // Traces from before node formats were recorded are RADV's.
        const std::string format =
            reader.settings().value("/bvh_format"_json_pointer, std::string("radv"));
        rebuilt = prepare_scene(scene, {}, 16.0f / 9.0f,
                                parse_bvh_format(format, "the trace's bvh_format"))
                      .build.image.words;
        image = rebuilt;
    }
    // With --timing: the replayed blocks of the chosen rays, one streams object per dispatch.
    const std::string ray_type = options.get("ray-type");
    TraceFrameBuilder builder(ray_type);
    std::function<void(const traces::TraceBlock&)> collect;
    if (options.flag_set("timing"))
        collect = [&](const traces::TraceBlock& block) { builder.add(block); };
    const auto report = traces::replay_trace(reader, image, collect, threads_from(options));
    nlohmann::ordered_json out = {{"ok", report.ok()},
                                  {"blocks", report.blocks},
                                  {"rays", report.rays},
                                  {"instructions", report.instructions},
                                  {"mismatched_rays", report.mismatched_rays},
                                  {"mismatches", nlohmann::json::array()}};
    for (const auto& m : report.mismatches)
        out["mismatches"].push_back(
            {{"block", m.block}, {"ray", m.ray}, {"instruction", m.instruction}, {"what", m.what}});
    if (options.flag_set("timing")) {
        if (builder.frame().empty())
            throw UsageError("the trace holds no '" + ray_type + "' rays to time");
        out["timing"] = time_frame(builder.frame(), *timing_config).to_json();
    }
    if (options.flag_set("json")) {
        std::cout << out.dump(2) << '\n';
    } else {
        std::printf("%s: %llu rays, %llu instructions replayed: %s\n", std::string(args[0]).c_str(),
                    static_cast<unsigned long long>(report.rays),
                    static_cast<unsigned long long>(report.instructions),
                    report.ok()
                        ? "all match"
                        : (std::to_string(report.mismatched_rays) + " rays differ").c_str());
        for (const auto& m : report.mismatches)
            std::printf("  block %u ray %u instruction %llu: %s\n", m.block, m.ray,
                        static_cast<unsigned long long>(m.instruction), m.what.c_str());
        if (out.contains("timing"))
            std::printf(
                "  timing: %s cycles, RA utilisation %.3f, SIMT efficiency %.3f\n  regime: %s\n",
                out["timing"]["cycles"]["total"].dump().c_str(),
                out["timing"]["ra"]["utilisation"].get<double>(),
                out["timing"]["simt_efficiency"].get<double>(),
                out["timing"]["regime"].dump().c_str());
    }
    return report.ok() ? 0 : 1;
}

}  // namespace

int run_trace(Args args) {
    if (args.empty() || args[0] == "--help" || args[0] == "-h") {
        std::printf("usage: bvhsim trace record|info|replay ...   (bvhsim trace <verb> --help)\n");
        return args.empty() ? 2 : 0;
    }
    const auto rest = args.subspan(1);
    try {
        if (args[0] == "record") return run_record(rest);
        if (args[0] == "info") return run_info(rest);
        if (args[0] == "replay") return run_replay(rest);
    } catch (const traces::TraceError& error) {
        std::fprintf(stderr, "bvhsim trace %.*s: %s\n", static_cast<int>(args[0].size()),
                     args[0].data(), error.what());
        return 2;
    }
    throw UsageError("unknown trace verb '" + std::string(args[0]) + "' (record, info or replay)");
}

}  // namespace bvhsim::cli
