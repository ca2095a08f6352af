// bvhsim timing: the cycle-approximate timing model (isa_model/timing/) on a trace's
// instruction streams or on a workload's, with the exact and the extended instruction side by
// side when both are given (isa_model/timing/README.md, docs/cli.md).
#include <chrono>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <iostream>

#include <nlohmann/json.hpp>

#include "bvhsim/timing/sensitivity.h"
#include "bvhsim/timing/simulate.h"
#include "bvhsim/traces/trace_reader.h"
#include "bvhsim/traversal/workload_timing.h"
#include "cli_args.h"
#include "ray_workloads.h"
#include "timing_setup.h"

namespace bvhsim::cli {
namespace {

// The streams of the workload's batches in frame order: the camera rays, then (with --rays
// ao) the AO rays from their hits.
// The timing model's own cost in this command (wall seconds in the simulator, the lane
// instructions it replayed): its speed, apart from building the scene and tracing.
struct ModelCost {
    double seconds = 0.0;
    uint64_t lane_instructions = 0;
};
ModelCost g_model_cost;

// The last dispatch of `frame` (the measured batch) after the ones before it on the same
// warm machine; gpu.scale "auto" is sized by `reference_rays`.
// With `repeats` 2, the frame runs twice on the same machine and the second is measured (the
// steady state of an animation whose previous frame left its lines in the caches).
// With `whole_frame` (a trace's dispatches) the measured part is every dispatch of the frame.
timing::TimingReport time_last_dispatch(const std::vector<timing::InstructionStreams>& frame,
                                        const timing::TimingConfig& config, uint64_t reference_rays,
                                        bool whole_frame, int repeats = 1) {
    const auto start = std::chrono::steady_clock::now();
    timing::FrameSimulator simulator(config, reference_rays);
    timing::TimingReport last;
    for (int repeat = 0; repeat < repeats; ++repeat)
        for (size_t d = 0; d < frame.size(); ++d) {
            const auto& streams = frame[d];
            timing::validate_streams(streams);
            simulator.begin_dispatch(streams.lod, streams.base_address);
            simulator.append(streams);
            const timing::TimingReport report = simulator.end_dispatch();
            if (d == 0 || !whole_frame)
                last = report;
            else
                last.add(report);
        }
    if (whole_frame && repeats == 1) last = simulator.frame();  // its unique lines too
    g_model_cost.seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    g_model_cost.lane_instructions += simulator.frame().lane_instructions;
    return last;
}

// gpu.scale "auto" is sized by the frame's rays per pass at one ray per pixel: its first
// batch (the camera rays of a workload; a trace's timed rays).
uint64_t reference_rays(const std::vector<timing::InstructionStreams>& frame) {
    return timing::ray_count(frame.front());
}

// The measured batch is one dispatch; the exact and extended instructions run on the same GPU.
nlohmann::json report(const std::vector<timing::InstructionStreams>& frame,
                      const std::vector<timing::InstructionStreams>* baseline,
                      const timing::TimingConfig& config, bool whole_frame) {
    const uint64_t reference = reference_rays(baseline ? *baseline : frame);
    const timing::TimingReport lod = time_last_dispatch(frame, config, reference, whole_frame);
    nlohmann::json out = lod.to_json();
    if (baseline) {
        const timing::TimingReport base =
            time_last_dispatch(*baseline, config, reference, whole_frame);
        const nlohmann::json both = timing::compare_reports(base, lod);
        out["baseline"] = both["baseline"];
        out["relative"] = both["relative"];
    }
    return out;
}

// The pieces' buffers (tens of MB, allocated and freed on several threads) go back to the
// system when freed: glibc's default raises its mmap threshold after the first such free and
// then keeps them in per-thread arenas, which added about 70 MB to the peak of a 1080p frame.
void keep_large_buffers_unpooled() {
#if defined(__GLIBC__)
    mallopt(M_MMAP_THRESHOLD, 1 << 20);
#endif
}

// The workload's frame timed as it is traced (time_workload), with the same keys as report().
nlohmann::json streamed_report(const Workload& workload, const PreparedScene& prepared,
                               const timing::TimingConfig& config) {
    const traversal::WorkloadTiming timed = traversal::time_workload(workload, prepared, config);
    g_model_cost.seconds += timed.model_seconds;
    g_model_cost.lane_instructions += timed.model_lane_instructions;
    nlohmann::json out = timed.measured.to_json();
    if (timed.baseline) {
        const nlohmann::json both = timing::compare_reports(*timed.baseline, timed.measured);
        out["baseline"] = both["baseline"];
        out["relative"] = both["relative"];
    }
    return out;
}

// --sensitivity: the same streams re-timed with each assumed parameter at the ends of its
// range, plus the steady-state caches of a repeated frame (the high end of cache warmth).
// `nominal` is report()'s output for the same streams, whose cycles are the band's centre.
nlohmann::json sensitivity(const std::vector<timing::InstructionStreams>& frame,
                           const std::vector<timing::InstructionStreams>& baseline,
                           const timing::TimingConfig& config, bool whole_frame,
                           const nlohmann::json& nominal) {
    const uint64_t reference = reference_rays(baseline);
    const auto cycles = [&](const std::vector<timing::InstructionStreams>& streams,
                            const timing::TimingConfig& variant, int repeats = 1) {
        return time_last_dispatch(streams, variant, reference, whole_frame, repeats).total_cycles;
    };
    std::vector<timing::SensitivityResult> results;
    for (const auto& variant : timing::sensitivity_variants(config)) {
        results.push_back({variant.parameter, variant.end, variant.value,
                           cycles(baseline, variant.config), cycles(frame, variant.config)});
    }
    results.push_back(
        {"caches", "high", "\"steady\"", cycles(baseline, config, 2), cycles(frame, config, 2)});
    return timing::sensitivity_json(nominal["baseline"]["cycles"]["total"].get<uint64_t>(),
                                    nominal["cycles"]["total"].get<uint64_t>(), results);
}

void print_summary(const nlohmann::json& r) {
    auto line = [](const char* label, const nlohmann::json& value) {
        std::cout << label << value.dump() << '\n';
    };
    line("cycles           ", r["cycles"]);
    line("ra               ", r["ra"]);
    line("simt_efficiency  ", r["simt_efficiency"]);
    line("gpu              ", r["gpu"]);
    line("regime           ", r["regime"]);
    if (r.contains("baseline")) line("baseline regime  ", r["baseline"]["regime"]);
    for (const char* level : {"l0", "l1", "l2"})
        std::cout << "cache " << level << "         " << r["cache"][level].dump() << '\n';
    if (r.contains("relative")) line("lod / baseline   ", r["relative"]);
    if (r.contains("model")) line("model            ", r["model"]);
    if (r.contains("sensitivity")) line("sensitivity      ", r["sensitivity"]["relative_cycles"]);
}

}  // namespace

int run_timing(Args args) {
    OptionParser options(
        "timing",
        "(--trace FILE [--baseline-trace FILE] | workload options) [--timing-config F] [--json]");
    options.value("trace", "FILE", "a trace recorded by bvhsim trace record")
        .value("baseline-trace", "FILE", "a second trace, shown as the baseline beside --trace")
        .value("ray-type", "TYPE", "the trace's rays to time: ao, camera, shadow, bounce or all",
               "all")
        .flag("json", "print JSON")
        .flag("sensitivity",
              "re-time with each assumed parameter at the ends of its range (needs a baseline: "
              "--baseline-trace or --angle > 0)");
    add_workload_options(options);
    add_timing_options(options, false);
    if (!options.parse(args)) return 0;
    const timing::TimingConfig config = *timing_from(options);
    const bool has_baseline = options.has("baseline-trace") ||
                              (!options.has("trace") && options.get_double("angle") > 0.0);
    if (options.flag_set("sensitivity") && !has_baseline)
        throw UsageError(
            "--sensitivity compares LOD with exact: give --baseline-trace or "
            "--angle > 0");
    nlohmann::json out;
    if (options.has("trace")) {
        // A trace is timed whole: its dispatches (of the chosen rays) as one frame.
        const auto streams = trace_frame(options.get("trace"), options.get("ray-type"));
        if (options.has("baseline-trace")) {
            const auto baseline =
                trace_frame(options.get("baseline-trace"), options.get("ray-type"));
            out = report(streams, &baseline, config, true);
            if (options.flag_set("sensitivity"))
                out["sensitivity"] = sensitivity(streams, baseline, config, true, out);
        } else {
            out = report(streams, nullptr, config, true);
        }
    } else {
        if (options.has("baseline-trace")) throw UsageError("--baseline-trace needs --trace");
        Workload workload = parse_workload(options);
        const PreparedScene prepared =
            prepare_scene(workload.scene, workload.view, workload.aspect());
        if (options.flag_set("sensitivity")) {  // every variant re-times the stored streams
            const auto streams = traversal::workload_streams(workload, prepared);
            Workload exact = workload;  // the exact instruction on the same rays' origins
            exact.angle_degrees = 0.0f;
            const auto baseline = traversal::workload_streams(exact, prepared);
            out = report(streams, &baseline, config, false);
            out["sensitivity"] = sensitivity(streams, baseline, config, false, out);
        } else {
            keep_large_buffers_unpooled();
            out = streamed_report(workload, prepared, config);
        }
        out["workload"] = workload_json(workload);
        out["view"] = view_json(prepared.view);
    }
    out["model"] = {
        {"seconds", g_model_cost.seconds},
        {"lane_instructions", g_model_cost.lane_instructions},
        {"lane_instructions_per_second",
         g_model_cost.seconds > 0.0
             ? static_cast<double>(g_model_cost.lane_instructions) / g_model_cost.seconds
             : 0.0}};
    if (options.flag_set("json"))
        std::cout << out.dump(2) << '\n';
    else
        print_summary(out);
    return 0;
}

}  // namespace bvhsim::cli
