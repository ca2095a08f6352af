// A traversal workload on a scene: camera rays, and AO rays from their hits (the paper's AO
// experiments), traced batch by batch on a backend. `bvhsim trace record` and `bvhsim timing`
// run one; each batch reaches a callback with its ray type, bounce and results.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "bvhsim/render/render_settings.h"
#include "bvhsim/scene/builtin_scenes.h"
#include "bvhsim/traversal/ray_cone.h"
#include "bvhsim/traversal/ray_workload.h"
#include "bvhsim/traversal/traversal_backend.h"
#include "cli_args.h"
#include "ray_options.h"
#include "scene_setup.h"
#include "view_options.h"

namespace bvhsim::cli {

using traversal::run_workload;
using traversal::Workload;
using traversal::workload_json;
using traversal::WorkloadBatch;

void add_workload_options(OptionParser& options);
Workload parse_workload(const OptionParser& options);

/// The render of a workload's scene and rays for `--mode ao|pt` (trace record, visits): mode,
/// size, seed, angle and AO rays from the workload, --spp and --max-bounces from `options`;
/// the AO length is left to the caller (it needs the loaded scene's size). Throws UsageError.
render::RenderSettings workload_render_settings(const Workload& workload,
                                                const OptionParser& options);

}  // namespace bvhsim::cli
