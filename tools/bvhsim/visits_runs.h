// visits_runs.h: the exact and LOD runs that `bvhsim visits` analyses, from a live workload,
// a live render (--mode ao|pt) or recorded traces, each re-walked against its node image.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "bvhsim/visits/run_visits.h"

namespace bvhsim::cli {

struct VisitRuns {
    std::optional<visits::RunVisits> exact, lod;
    std::vector<uint32_t> image;    ///< the node memory both runs were traced on
    nlohmann::ordered_json source;  ///< what was run or read
    std::string label;              ///< scene, rays or mode, angle: for the why line
};

/// --mode, --spp, --max-bounces (render runs) beside the workload options.
void add_render_run_options(OptionParser& options);

/// A live run: the workload (camera + AO or camera rays), or with --mode the renderer's
/// batches; always an exact run and a LOD run at the workload's angle (at T = 0 one run is
/// both).
VisitRuns live_runs(const OptionParser& options);

/// One trace (exact when recorded at T = 0, else LOD) or, with a baseline, both.
VisitRuns trace_runs(const std::string& path, const std::string* baseline_path, unsigned threads);

}  // namespace bvhsim::cli
