// visits_runs.h: the CLI's side of the runs `bvhsim visits` analyses
// (bvhsim/visits/visit_runs.h): the render-run options, and a live run from the options.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bvhsim/visits/visit_runs.h"
#include "cli_args.h"

namespace bvhsim::cli {

using visits::trace_runs;
using visits::VisitRuns;

/// --mode, --spp, --max-bounces (render runs) beside the workload options.
void add_render_run_options(OptionParser& options);

/// A live run: the workload (camera + AO or camera rays), or with --mode the renderer's
/// batches; always an exact run and a LOD run at the workload's angle (at T = 0 one run is
/// both).
VisitRuns live_runs(const OptionParser& options);

}  // namespace bvhsim::cli
