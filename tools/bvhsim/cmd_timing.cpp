// bvhsim timing: the cycle-approximate timing model (isa_model/timing/) on a trace's
// instruction streams or on a workload's, with the exact and the extended instruction side by
// side when both are given (isa_model/timing/README.md, docs/cli.md).
#include <cstdlib>  // defines __GLIBC__ on glibc
#include <iostream>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <nlohmann/json.hpp>

#include "bvhsim/timing/frame_comparison.h"
#include "bvhsim/timing/sensitivity.h"
#include "bvhsim/timing/simulate.h"
#include "bvhsim/traces/trace_reader.h"
#include "bvhsim/traversal/workload_timing.h"
#include "cli_args.h"
#include "ray_workloads.h"
#include "timing_setup.h"

namespace bvhsim::cli {
namespace {

// The pieces' buffers (tens of MB, allocated and freed on several threads) go back to the
// system when freed: glibc's default raises its mmap threshold after the first such free and
// then keeps them in per-thread arenas, which added about 70 MB to the peak of a 1080p frame.
void keep_large_buffers_unpooled() {
#if defined(__GLIBC__)
    mallopt(M_MMAP_THRESHOLD, 1 << 20);
#endif
}

// The workload's frame timed as it is traced (time_workload), with compare_frames()'s keys.
// The scene is released after the camera dispatch: the AO rays need only the node image.
nlohmann::json streamed_report(const Workload& workload, PreparedScene& prepared,
                               const timing::TimingConfig& config, traversal::TimingDensity density,
                               timing::ModelCost& cost) {
    const traversal::WorkloadTiming timed =
        traversal::time_workload_releasing_scene(workload, prepared, config, density);
    cost.add(timed.model_seconds, timed.model_lane_instructions);
    return timing::comparison_json(timed.measured, timed.baseline ? &*timed.baseline : nullptr);
}

// The band of the density rule: every variant's exact and LOD frame traced and timed again
// (the bands' warm-up rows are not streams a stored frame could replay).
nlohmann::json density_sensitivity(const Workload& workload, const PreparedScene& prepared,
                                   const timing::TimingConfig& config,
                                   const nlohmann::json& nominal, timing::ModelCost& cost) {
    std::vector<timing::SensitivityResult> results;
    std::vector<timing::SensitivityVariant> variants = timing::sensitivity_variants(config);
    const uint64_t policy_cycles = workload.accept.extra_test_cycles();
    if (policy_cycles > 0) timing::add_policy_cycle_variants(variants, config);
    for (auto variant : variants) {
        // time_workload adds the policy's own cycles itself, so a policy-cost variant's config
        // carries the difference to its end (skipped where lod_extra_latency would go below 0).
        const uint64_t wanted = timing::variant_policy_cycles(variant, policy_cycles);
        if (variant.config.lod_extra_latency_cycles + wanted < policy_cycles) continue;
        variant.config.lod_extra_latency_cycles += wanted;
        variant.config.lod_extra_latency_cycles -= policy_cycles;
        const traversal::WorkloadTiming timed = traversal::time_workload(
            workload, prepared, variant.config, traversal::TimingDensity::kFrame);
        cost.add(timed.model_seconds, timed.model_lane_instructions);
        results.push_back({variant.parameter, variant.end, variant.value,
                           timed.baseline->total_cycles, timed.measured.total_cycles});
    }
    return timing::sensitivity_json(nominal["exact"]["cycles"]["total"].get<uint64_t>(),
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
    if (r.contains("exact")) line("exact regime     ", r["exact"]["regime"]);
    for (const char* level : {"l0", "l1", "l2"})
        std::cout << "cache " << level << "         " << r["cache"][level].dump() << '\n';
    if (r.contains("relative")) line("lod / exact      ", r["relative"]);
    if (r.contains("density")) line("density          ", r["density"]);
    if (r.contains("model")) line("model            ", r["model"]);
    if (r.contains("sensitivity")) line("sensitivity      ", r["sensitivity"]["relative_cycles"]);
}

}  // namespace

int run_timing(Args args) {
    OptionParser options(
        "timing",
        "(--trace FILE [--exact-trace FILE] | workload options) [--timing-config F] [--json]");
    options.value("trace", "FILE", "a trace recorded by bvhsim trace record")
        .value("exact-trace", "FILE", "the exact trace, shown beside --trace and compared with it")
        .deprecated_alias("baseline-trace", "exact-trace")
        .value("ray-type", "TYPE", "the trace's rays to time: ao, camera, shadow, bounce or all",
               "all")
        .flag("json", "print JSON")
        .flag("sensitivity",
              "re-time with each assumed parameter at the ends of its range (needs a baseline: "
              "--exact-trace or --angle > 0)");
    add_workload_options(options);
    add_timing_options(options, false);
    add_density_option(options);
    if (!options.parse(args)) return 0;
    const timing::TimingConfig config = *timing_from(options);
    const traversal::TimingDensity density = timing_density_from(options);
    const bool has_baseline =
        options.has("exact-trace") || (!options.has("trace") && options.get_double("angle") > 0.0);
    if (options.flag_set("sensitivity") && !has_baseline)
        throw UsageError(
            "--sensitivity compares LOD with exact: give --exact-trace or "
            "--angle > 0");
    timing::ModelCost cost;  // the model's own, reported under "model"
    nlohmann::json out;
    if (options.has("trace")) {
        // A trace is timed whole: its dispatches (of the chosen rays) as one frame.
        const auto streams = trace_frame(options.get("trace"), options.get("ray-type"));
        if (options.has("exact-trace")) {
            const auto baseline = trace_frame(options.get("exact-trace"), options.get("ray-type"));
            out = timing::compare_frames(streams, &baseline, config, true, cost);
            if (options.flag_set("sensitivity"))
                out["sensitivity"] =
                    timing::frame_sensitivity(streams, baseline, config, true, out, cost);
        } else {
            out = timing::compare_frames(streams, nullptr, config, true, cost);
        }
    } else {
        if (options.has("exact-trace")) throw UsageError("--exact-trace needs --trace");
        Workload workload = parse_workload(options);
        PreparedScene prepared = prepare_scene(workload.scene, workload.view, workload.aspect(),
                                               workload.format, workload.accept.reads_coverage());
        if (options.flag_set("sensitivity") && density == traversal::TimingDensity::kFrame) {
            const traversal::WorkloadTiming timed =
                traversal::time_workload(workload, prepared, config, density);
            cost.add(timed.model_seconds, timed.model_lane_instructions);
            out = timing::comparison_json(timed.measured,
                                          timed.baseline ? &*timed.baseline : nullptr);
            out["sensitivity"] = density_sensitivity(workload, prepared, config, out, cost);
        } else if (options.flag_set("sensitivity")) {  // every variant re-times the streams
            const auto streams = traversal::workload_streams(workload, prepared);
            Workload exact = workload;  // the exact instruction on the same rays' origins
            exact.angle_degrees = 0.0f;
            const auto baseline = traversal::workload_streams(exact, prepared);
            out = timing::compare_frames(streams, &baseline, config, false, cost);
            out["sensitivity"] =
                timing::frame_sensitivity(streams, baseline, config, false, out, cost);
        } else {
            keep_large_buffers_unpooled();
            out = streamed_report(workload, prepared, config, density, cost);
        }
        out["density"] = traversal::density_json(
            density == traversal::TimingDensity::kFrame
                ? traversal::density_plan(workload.width, workload.height,
                                          workload.rays == "ao" ? workload.ao_rays : 1)
                : traversal::own_plan(workload.width, workload.height),
            density);
        out["workload"] = workload_json(workload);
        out["view"] = view_json(prepared.view);
    }
    out["model"] = {
        {"seconds", cost.seconds},
        {"lane_instructions", cost.lane_instructions},
        {"lane_instructions_per_second",
         cost.seconds > 0.0 ? static_cast<double>(cost.lane_instructions) / cost.seconds : 0.0}};
    return print_report(options, out, print_summary);
}

}  // namespace bvhsim::cli
