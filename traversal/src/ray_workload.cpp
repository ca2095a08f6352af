#include "bvhsim/traversal/ray_workload.h"

#include <chrono>
#include <vector>

#include "bvhsim/traversal/ray_batches.h"
#include "bvhsim/traversal/ray_cone.h"

namespace bvhsim::traversal {

void run_workload(const Workload& w, const bvh::PreparedScene& prepared,
                  const TraversalOptions& options,
                  const std::function<void(const WorkloadBatch&)>& on_batch) {
    auto backend = make_backend(w.backend, w.threads);
    const NodeImageView view{prepared.build.image.words, prepared.build.image.root_pointer(),
                             prepared.build.image.coverage};
    auto trace = [&](const std::string& type, const std::vector<BvhTraversalRay>& rays,
                     TraversalResult& result) {
        const auto start = std::chrono::steady_clock::now();
        backend->trace(view, rays, options, result);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        on_batch({type, 0, rays, result, seconds});
    };
    std::vector<BvhTraversalRay> camera =
        traversal::camera_rays(prepared.scene.camera, w.width, w.height, w.camera_key());
    const traversal::RayCone cone = traversal::ao_cone(w.angle_degrees, 0.0f, w.accept);
    if (w.rays == "camera") {
        for (auto& ray : camera) traversal::set_cone(ray, cone);
    }
    TraversalResult camera_result;
    trace("camera", camera, camera_result);
    if (w.rays != "ao") return;
    std::vector<traversal::SurfacePoint> points;
    for (size_t i = 0; i < camera.size(); ++i)
        points.push_back(traversal::surface_point(prepared.scene, prepared.build.image, camera[i],
                                                  camera_result.hits[i]));
    const auto ao = traversal::ao_rays(points, w.ao_settings(prepared.size, w.angle_degrees),
                                       prepared.size, w.ao_key());
    TraversalResult ao_result;
    trace("ao", ao, ao_result);
}

nlohmann::json workload_json(const Workload& w) {
    nlohmann::json out = {{"scene", w.scene},
                          {"rays", w.rays},
                          {"width", w.width},
                          {"height", w.height},
                          {"angle_degrees", w.angle_degrees},
                          {"lod_policy", w.accept.name()},
                          {"ao_rays", w.ao_rays},
                          {"backend", w.backend},
                          {"seed", w.seed}};
    out["ao_length"] = w.ao_length ? nlohmann::json(*w.ao_length) : nlohmann::json(nullptr);
    out["bvh_format"] = bvh::format_name(w.format);
    return out;
}

}  // namespace bvhsim::traversal
