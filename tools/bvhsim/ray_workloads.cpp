#include "ray_workloads.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "bvh_format_options.h"
#include "bvhsim/scene/builtin_scenes.h"
#include "bvhsim/traversal/ray_batches.h"
#include "bvhsim/traversal/ray_cone.h"
#include "ray_options.h"
#include "render_options.h"

namespace bvhsim::cli {

void add_workload_options(OptionParser& options) {
    options
        .value("scene", "S", "built-in scene name or .gltf/.glb path",
               std::string(scene::kDefaultSceneName))
        .value("rays", "KIND", "ao (any-hit AO rays from the camera rays' hits) or camera", "ao")
        .value("angle", "T", "LOD cone half-angle of the rays in degrees (0 = exact)", "0")
        .value("ao-length", "L", "AO ray length in scene units (default: 0.1 x scene diagonal)");
    add_lod_policy_option(options);
    add_ray_options(options);
    add_view_options(options);
    add_bvh_format_options(options);
}

Workload parse_workload(const OptionParser& options) {
    Workload w;
    w.scene = options.get("scene");
    w.rays = options.get("rays");
    if (w.rays != "ao" && w.rays != "camera") throw UsageError("--rays must be ao or camera");
    w.angle_degrees = static_cast<float>(options.get_double("angle"));
    traversal::check_policy({w.angle_degrees, 0.0f, {}});
    w.accept = lod_policy_from(options);
    if (options.has("ao-length")) {
        w.ao_length = static_cast<float>(options.get_double("ao-length"));
        if (!(*w.ao_length > 0.0f) || !std::isfinite(*w.ao_length))
            throw UsageError("--ao-length must be positive");
    }
    const RayOptions rays = ray_options_from(options);
    w.width = rays.width;
    w.height = rays.height;
    w.ao_rays = rays.ao_rays;
    w.backend = rays.backend;
    w.threads = rays.threads;
    w.seed = rays.seed;
    w.view = view_request_from(options);
    w.format = bvh_format_from(options);
    return w;
}

render::RenderSettings workload_render_settings(const Workload& workload,
                                                const OptionParser& options) {
    render::RenderSettings settings;
    try {
        settings.mode = render::parse_mode(options.get("mode"));
    } catch (const std::invalid_argument& error) {
        throw UsageError(std::string("--mode: ") + error.what());
    }
    settings.width = workload.width;
    settings.height = workload.height;
    settings.seed = workload.seed;
    settings.policy.angle_degrees = workload.angle_degrees;
    settings.policy.accept = workload.accept;
    settings.ao_rays = workload.ao_rays;
    settings.spp = static_cast<int>(options.get_int_in("spp", 1, 65536));
    settings.max_bounces = static_cast<int>(options.get_int_in("max-bounces", 0, 64));
    return settings;
}

}  // namespace bvhsim::cli
