// ray_workload.h: a traversal workload on a prepared scene: camera rays, and AO rays from
// their hits (the paper's AO experiments), traced batch by batch on a backend. `bvhsim trace
// record`, `bvhsim timing` and `bvhsim visits` run one; each batch reaches a callback with its
// ray type, bounce and results.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "bvhsim/bvh/prepared_scene.h"
#include "bvhsim/scene/builtin_scenes.h"
#include "bvhsim/scene/view_request.h"
#include "bvhsim/traversal/ray_batches.h"
#include "bvhsim/traversal/traversal_backend.h"

namespace bvhsim::traversal {

/// What a workload traces (the CLI's --scene, --rays, --size, --angle, --lod-policy, --ao-length,
/// --ao-rays,
/// --backend, --threads, --seed, --view/--camera).
struct Workload {
    std::string scene{scene::kDefaultSceneName};
    std::string rays = "ao";  ///< "camera" or "ao"
    int width = 320, height = 180;
    float angle_degrees = 0.0f;      ///< the AO cone's half-angle T
    traversal::AcceptPolicy accept;  ///< --lod-policy (docs/lod_policies.md)
    std::optional<float> ao_length;  ///< default: 0.1 x the scene diagonal
    int ao_rays = 1;                 ///< AO rays per camera hit
    std::string backend = "cpu";
    unsigned threads = 0;
    uint32_t seed = 1;
    scene::ViewRequest view;  ///< --view / --camera
    bvh::NodeFormat format;   ///< --bvh-format and its finer options

    float aspect() const { return static_cast<float>(width) / static_cast<float>(height); }
    /// The random keys of its camera and AO rays: every generator of its rays uses these, so
    /// the traced, the recorded and the timed workload see the same rays.
    traversal::RandomKey camera_key() const { return {seed, 0, 0, 0}; }
    traversal::RandomKey ao_key() const { return {seed + 1, 0, 0, 1}; }
    /// Its AO rays' settings at the cone half-angle `angle` on a scene of diagonal `scene_size`.
    traversal::AoSettings ao_settings(float scene_size, float angle) const {
        traversal::AoSettings settings;
        settings.rays_per_hit = ao_rays;
        settings.length = ao_length.value_or(0.1f * scene_size);
        settings.angle_degrees = angle;
        settings.accept = accept;
        return settings;
    }
};

/// One traced batch, as run_workload hands it to its callback.
struct WorkloadBatch {
    std::string ray_type;
    uint32_t bounce = 0;
    std::span<const BvhTraversalRay> rays;
    const TraversalResult& result;
    double seconds = 0.0;  ///< traversal wall time of this batch
};

/// Traces the workload's batches in order (camera, then AO) and hands each to `on_batch`.
void run_workload(const Workload& workload, const bvh::PreparedScene& scene,
                  const TraversalOptions& options,
                  const std::function<void(const WorkloadBatch&)>& on_batch);

/// {scene, rays, width, height, angle_degrees, lod_policy, ao_rays, backend, seed, ao_length,
/// bvh_format}.
nlohmann::json workload_json(const Workload& workload);

}  // namespace bvhsim::traversal
