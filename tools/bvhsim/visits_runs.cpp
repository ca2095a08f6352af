#include "visits_runs.h"

#include "ray_workloads.h"

namespace bvhsim::cli {

void add_render_run_options(OptionParser& options) {
    options
        .value("mode", "ao|pt",
               "analyse a render's batches (every ray type and bounce) instead "
               "of the workload")
        .value("spp", "N", "with --mode: samples per pixel", "1")
        .value("max-bounces", "N", "with --mode pt: path vertices after the camera hit", "4");
}

VisitRuns live_runs(const OptionParser& options) {
    const Workload workload = parse_workload(options);
    if (!options.has("mode")) return visits::workload_runs(workload);
    return visits::render_runs(workload, workload_render_settings(workload, options));
}

}  // namespace bvhsim::cli
