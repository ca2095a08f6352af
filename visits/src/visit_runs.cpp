#include "bvhsim/visits/visit_runs.h"

#include <cstdio>
#include <stdexcept>

#include "bvhsim/render/render_session.h"
#include "bvhsim/traces/trace_reader.h"
#include "bvhsim/traces/trace_replay.h"

namespace bvhsim::visits {

using traversal::Workload;
using traversal::WorkloadBatch;

namespace {

TraceSetup trace_setup(std::span<const uint32_t> image, std::span<const uint32_t> coverage,
                       const BvhDescriptor& desc, uint32_t model_options, uint32_t stack_limit) {
    TraceSetup setup;
    setup.memory = {image.data(), image.size(), coverage.data(), coverage.size()};
    setup.desc = desc;
    setup.root = BVH_NODE_BOX32;
    setup.model_options = model_options;
    setup.stack_limit = stack_limit;
    setup.root_diagonal = root_box_diagonal(setup.memory, desc, setup.root);
    return setup;
}

// The setup the live backends trace with (default TraversalOptions, as the renderers and
// workloads use), on the image's coverage table where it has one.
TraceSetup live_setup(const bvh::BvhImage& image) {
    const traversal::TraversalOptions options;
    const traversal::NodeImageView view{image.words, BVH_NODE_BOX32, image.coverage};
    return trace_setup(image.words, image.coverage, traversal::descriptor_for(view, options),
                       options.model.core_flags(), options.stack_limit);
}

BatchView batch_view(std::string type, uint32_t bounce, std::span<const BvhTraversalRay> rays,
                     const traversal::TraversalResult& result) {
    return {std::move(type),       bounce,      rays,
            result.counters,       result.hits, result.stream_offsets,
            result.stream_pointers};
}

std::string angle_text(double degrees) {
    char text[32];
    std::snprintf(text, sizeof text, "T = %g", degrees);
    return text;
}

RunVisits workload_run(const Workload& workload, const bvh::PreparedScene& prepared,
                       const TraceSetup& setup) {
    VisitCollector collector(setup, workload.threads);
    traversal::TraversalOptions options;
    options.record_streams = true;
    run_workload(workload, prepared, options, [&](const WorkloadBatch& batch) {
        collector.add_batch(batch_view(batch.ray_type, batch.bounce, batch.rays, batch.result));
    });
    return collector.take();
}

}  // namespace

VisitRuns workload_runs(const Workload& workload) {
    bvh::PreparedScene prepared =
        bvh::prepare_scene(workload.scene, workload.view, workload.aspect(), workload.format,
                           workload.accept.reads_coverage());
    const TraceSetup setup = live_setup(prepared.build.image);
    VisitRuns runs;
    Workload exact = workload;
    exact.angle_degrees = 0.0f;
    runs.exact = workload_run(exact, prepared, setup);
    runs.lod =
        workload.angle_degrees > 0.0f ? workload_run(workload, prepared, setup) : *runs.exact;
    runs.source = {{"kind", "workload"}, {"workload", workload_json(workload)}};
    runs.label = workload.scene + " " + workload.rays + " " + angle_text(workload.angle_degrees);
    runs.lod_policy = workload.accept.name();
    runs.image = std::move(prepared.build.image.words);
    return runs;
}

namespace {

RunVisits render_run(render::RenderSession& session, render::RenderSettings settings,
                     float angle_degrees, const TraceSetup& setup, unsigned threads) {
    settings.policy.angle_degrees = angle_degrees;
    VisitCollector collector(setup, threads);
    session.context.on_batch = [&](render::RayType type, int bounce,
                                   std::span<const BvhTraversalRay> rays,
                                   const traversal::TraversalResult& result) {
        collector.add_batch(batch_view(std::string(render::ray_type_name(type)),
                                       static_cast<uint32_t>(bounce), rays, result));
    };
    render::render(session.context, settings, [](int, int) {});
    session.context.on_batch = nullptr;
    return collector.take();
}

}  // namespace

VisitRuns render_runs(const Workload& workload, render::RenderSettings settings) {
    auto session = render::open_render_session(
        traversal::make_backend(workload.backend, workload.threads), workload.scene,
        workload.threads, false, workload.view, workload.aspect(), workload.format,
        workload.accept.reads_coverage());
    settings.ao_length = workload.ao_length.value_or(0.1f * session->prepared.size);
    const TraceSetup setup = live_setup(session->prepared.build.image);
    VisitRuns runs;
    runs.exact = render_run(*session, settings, 0.0f, setup, workload.threads);
    runs.lod = workload.angle_degrees > 0.0f
                   ? render_run(*session, settings, workload.angle_degrees, setup, workload.threads)
                   : *runs.exact;
    runs.source = {{"kind", "render"},
                   {"workload", workload_json(workload)},
                   {"render",
                    {{"mode", render::mode_name(settings.mode)},
                     {"spp", settings.spp},
                     {"max_bounces", settings.max_bounces}}}};
    runs.lod_policy = workload.accept.name();
    runs.label = workload.scene + " " + render::mode_name(settings.mode) + " " +
                 angle_text(workload.angle_degrees);
    runs.image = std::move(session->prepared.build.image.words);
    return runs;
}

namespace {

struct TraceRun {
    RunVisits visits;
    bool lod = false;
    nlohmann::json settings;
};

// Reads and observes one trace; a trace whose observed trace differs is a VisitMismatch naming it.
TraceRun read_trace(const std::string& path, unsigned threads, bvh::NodeWords* image) {
    traces::TraceReader reader(path);
    if (!reader.image())
        throw std::invalid_argument("the trace '" + path +
                                    "' carries no node image (record it with --embed-image)");
    traces::check_fingerprint(reader, *reader.image());
    const auto& header = reader.header();
    const TraceSetup setup = trace_setup(*reader.image(), {}, bvh_descriptor_decode(header.tsharp),
                                         header.model_options, header.stack_limit);
    VisitCollector collector(setup, threads);
    std::vector<uint32_t> coverage;  // built at the first block whose rays read it
    TraceRun run;
    traces::TraceBlock block;
    try {
        while (reader.next(block)) {
            if (coverage.empty() && traces::rays_read_coverage(block.rays)) {
                coverage = traces::replay_coverage_table(*reader.image(), threads);
                collector.use_coverage(coverage);
            }
            for (const auto& ray : block.rays) run.lod = run.lod || (ray.flags & BVH_RAY_LOD);
            collector.add_batch({block.ray_type, block.bounce, block.rays, block.counters,
                                 block.hits, block.stream_offsets, block.stream_pointers});
        }
    } catch (const VisitMismatch& mismatch) {
        throw VisitMismatch("'" + path + "': " + mismatch.what());
    }
    run.settings = reader.settings();
    const auto workload = run.settings.find("workload");
    if (workload != run.settings.end() && workload->contains("angle_degrees") &&
        (*workload)["angle_degrees"].is_number())
        run.lod = run.lod || (*workload)["angle_degrees"].get<double>() > 0.0;
    run.visits = collector.take();
    if (image) image->assign(reader.image()->begin(), reader.image()->end());
    return run;
}

std::string trace_label(const nlohmann::json& settings) {
    const auto workload = settings.find("workload");
    if (workload == settings.end() || !workload->is_object()) return "trace";
    std::string label = workload->value("scene", std::string("trace"));
    if (settings.contains("render") && settings["render"].contains("mode"))
        label += " " + settings["render"]["mode"].get<std::string>();
    else
        label += " " + workload->value("rays", std::string("rays"));
    return label + " " + angle_text(workload->value("angle_degrees", 0.0));
}

}  // namespace

VisitRuns trace_runs(const std::string& path, const std::string* exact_path, unsigned threads) {
    VisitRuns runs;
    TraceRun main = read_trace(path, threads, &runs.image);
    runs.source = {{"kind", "trace"}, {"trace", path}, {"settings", main.settings}};
    runs.label = trace_label(main.settings);
    runs.lod_policy =
        main.settings.value("/workload/lod_policy"_json_pointer, std::string("paper"));
    if (!exact_path) {
        (main.lod ? runs.lod : runs.exact) = std::move(main.visits);
        return runs;
    }
    bvh::NodeWords exact_image;
    TraceRun exact = read_trace(*exact_path, threads, &exact_image);
    if (exact_image != runs.image)
        throw std::invalid_argument("the exact trace '" + *exact_path +
                                    "' was recorded on another node image than '" + path + "'");
    runs.source["baseline_trace"] = *exact_path;  // deprecated: exact_trace
    runs.source["exact_trace"] = *exact_path;
    runs.exact = std::move(exact.visits);
    runs.lod = std::move(main.visits);
    return runs;
}

}  // namespace bvhsim::visits
