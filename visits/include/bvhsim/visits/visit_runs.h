// visit_runs.h: the exact and LOD runs that `bvhsim visits` analyses, from a live workload,
// a live render or recorded traces, each observed on its node image.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bvhsim/render/render_settings.h"
#include "bvhsim/traversal/ray_workload.h"
#include "bvhsim/visits/run_visits.h"

namespace bvhsim::visits {

struct VisitRuns {
    std::optional<RunVisits> exact, lod;
    bvh::NodeWords image;           ///< the node memory both runs were traced on
    nlohmann::ordered_json source;  ///< what was run or read
    std::string label;              ///< scene, rays or mode, angle: for the why line
    /// The LOD run's acceptance policy, canonical (docs/lod_policies.md; a trace's settings
    /// name it, "paper" for traces recorded before policies).
    std::string lod_policy = "paper";
};

/// The workload (camera + AO or camera rays) traced exact and at its angle (at T = 0 one run
/// is both).
VisitRuns workload_runs(const traversal::Workload& workload);

/// The renderer's batches (every ray type and bounce) of `settings` on the workload's scene,
/// view and backend, exact and at the workload's angle. settings.ao_length is replaced by the
/// workload's (default 0.1 x the scene diagonal).
VisitRuns render_runs(const traversal::Workload& workload, render::RenderSettings settings);

/// One trace (exact when recorded at T = 0, else LOD) or, with a baseline, both. Throws
/// std::invalid_argument for a trace without its node image or two traces of different images.
VisitRuns trace_runs(const std::string& path, const std::string* exact_path, unsigned threads);

}  // namespace bvhsim::visits
