// bvhsim timing: the cycle-approximate timing model (isa_model/timing/) on a trace's
// instruction streams or on a workload's, with the exact and the extended instruction side by
// side when both are given (shared/DESIGN.md §9, §10).
#include <iostream>

#include <nlohmann/json.hpp>

#include "bvhsim/cli_args.h"
#include "bvhsim/ray_workloads.h"
#include "bvhsim/timing/simulate.h"
#include "bvhsim/timing_setup.h"
#include "trace_reader.h"

namespace bvhsim::cli {
namespace {

// The streams of a trace's rays of one type ("all" takes every block).
timing::InstructionStreams trace_streams(const std::string& path, const std::string& ray_type) {
    traces::TraceReader reader(path);
    traces::TraceBlock block;
    timing::InstructionStreams streams;
    while (reader.next(block))
        if (ray_type == "all" || block.ray_type == ray_type)
            append_streams(streams, block.rays, block.stream_offsets, block.stream_pointers);
    if (streams.offsets.size() < 2)
        throw UsageError("the trace '" + path + "' holds no '" + ray_type + "' rays");
    return streams;
}

// The streams of the workload's measured batch (AO rays, or camera rays with --rays camera).
timing::InstructionStreams workload_streams(const Workload& workload,
                                            const PreparedScene& prepared) {
    timing::InstructionStreams streams;
    traversal::TraversalOptions options;
    options.record_streams = true;
    run_workload(workload, prepared, options, [&](const WorkloadBatch& batch) {
        if (batch.ray_type == workload.rays)
            append_streams(streams, batch.rays, batch.result.stream_offsets,
                           batch.result.stream_pointers);
    });
    return streams;
}

nlohmann::json report(const timing::InstructionStreams& streams,
                      const timing::InstructionStreams* baseline,
                      const timing::TimingConfig& config) {
    const timing::TimingReport lod = timing::simulate(streams, config);
    nlohmann::json out = lod.to_json();
    if (baseline) {
        const timing::TimingReport base = timing::simulate(*baseline, config);
        const nlohmann::json both = timing::compare_reports(base, lod);
        out["baseline"] = both["baseline"];
        out["relative"] = both["relative"];
    }
    return out;
}

void print_summary(const nlohmann::json& r) {
    auto line = [](const char* label, const nlohmann::json& value) {
        std::cout << label << value.dump() << '\n';
    };
    line("cycles           ", r["cycles"]);
    line("ra               ", r["ra"]);
    line("simt_efficiency  ", r["simt_efficiency"]);
    for (const char* level : {"l0", "l1", "l2"})
        std::cout << "cache " << level << "         " << r["cache"][level].dump() << '\n';
    if (r.contains("relative")) line("lod / baseline   ", r["relative"]);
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
        .flag("json", "print JSON");
    add_workload_options(options);
    add_timing_options(options, false);
    if (!options.parse(args)) return 0;
    const timing::TimingConfig config = *timing_from(options);
    nlohmann::json out;
    if (options.has("trace")) {
        const auto streams = trace_streams(options.get("trace"), options.get("ray-type"));
        if (options.has("baseline-trace")) {
            const auto baseline =
                trace_streams(options.get("baseline-trace"), options.get("ray-type"));
            out = report(streams, &baseline, config);
        } else {
            out = report(streams, nullptr, config);
        }
    } else {
        if (options.has("baseline-trace")) throw UsageError("--baseline-trace needs --trace");
        Workload workload = parse_workload(options);
        const PreparedScene prepared =
            prepare_scene(workload.scene, workload.view, workload.aspect());
        const auto streams = workload_streams(workload, prepared);
        if (workload.angle_degrees > 0.0f) {  // the exact instruction on the same rays' origins
            Workload exact = workload;
            exact.angle_degrees = 0.0f;
            const auto baseline = workload_streams(exact, prepared);
            out = report(streams, &baseline, config);
        } else {
            out = report(streams, nullptr, config);
        }
        out["workload"] = workload_json(workload);
        out["view"] = view_json(prepared.view);
    }
    if (options.flag_set("json"))
        std::cout << out.dump(2) << '\n';
    else
        print_summary(out);
    return 0;
}

}  // namespace bvhsim::cli
