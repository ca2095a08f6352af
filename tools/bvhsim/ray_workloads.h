// A traversal workload on a scene: camera rays, and AO rays from their hits (the paper's AO
// experiments), traced batch by batch on a backend. `bvhsim trace record` and `bvhsim timing`
// run one; each batch reaches a callback with its ray type, bounce and results.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "bvhsim/traversal/traversal_backend.h"
#include "cli_args.h"
#include "scene_setup.h"
#include "view_options.h"
#include "bvhsim/traversal/ray_cone.h"
#include "bvhsim/render/render_settings.h"
#include "bvhsim/scene/builtin_scenes.h"

namespace bvhsim::cli {

struct Workload {
    std::string scene{scene::kDefaultSceneName};
    std::string rays = "ao";  ///< "camera" or "ao"
    int width = 320, height = 180;
    float angle_degrees = 0.0f;      ///< the AO cone's half-angle T
    std::optional<float> ao_length;  ///< default: 0.1 x the scene diagonal
    int ao_rays = 1;                 ///< AO rays per camera hit
    std::string backend = "cpu";
    unsigned threads = 0;
    uint32_t seed = 1;
    ViewRequest view;  ///< --view / --camera

    float aspect() const { return static_cast<float>(width) / static_cast<float>(height); }
};

struct WorkloadBatch {
    std::string ray_type;
    uint32_t bounce = 0;
    std::span<const BvhTraversalRay> rays;
    const traversal::TraversalResult& result;
    double seconds = 0.0;  ///< traversal wall time of this batch
};

void add_workload_options(OptionParser& options);
Workload parse_workload(const OptionParser& options);
nlohmann::json workload_json(const Workload& workload);

/// The render of a workload's scene and rays for `--mode ao|pt` (trace record, visits): mode,
/// size, seed, angle and AO rays from the workload, --spp and --max-bounces from `options`;
/// the AO length is left to the caller (it needs the loaded scene's size). Throws UsageError.
render::RenderSettings workload_render_settings(const Workload& workload,
                                                const OptionParser& options);

/// Traces the workload's batches in order (camera, then AO) and hands each to `on_batch`.
void run_workload(const Workload& workload, const PreparedScene& scene,
                  const traversal::TraversalOptions& options,
                  const std::function<void(const WorkloadBatch&)>& on_batch);

}  // namespace bvhsim::cli
