#include "bench_fixtures.h"

#include <map>
#include <mutex>

#include "bvhsim/scene/builtin_scenes.h"
#include "bvhsim/traversal/ray_batches.h"
#include "bvhsim/traversal/ray_cone.h"
#include "bvhsim/traversal/traversal_backend.h"

namespace bvhsim::bench {

const BenchScene& bench_scene(const std::string& name) {
    static std::map<std::string, std::unique_ptr<BenchScene>> cache;
    static std::mutex mutex;
    std::lock_guard lock(mutex);
    auto& entry = cache[name];
    if (entry) return *entry;
    entry = std::make_unique<BenchScene>();
    BenchScene& s = *entry;
    s.scene = scene::find_builtin_scene(name)->generate();
    s.build = bvh::build_bvh(s.scene);
    s.size = glm::length(scene::scene_bounds(s.scene).extent());
    s.camera = traversal::camera_rays(s.scene.camera, 480, 270, {1, 0, 0, 0});
    traversal::TraversalResult hits;
    traversal::make_backend("cpu")->trace({s.build.image.words, BVH_NODE_BOX32}, s.camera, {},
                                          hits);
    std::vector<traversal::SurfacePoint> points;
    for (size_t i = 0; i < s.camera.size(); ++i)
        points.push_back(
            traversal::surface_point(s.scene, s.build.image, s.camera[i], hits.hits[i]));
    traversal::AoSettings settings;
    settings.length = 0.1f * s.size;
    s.ao = traversal::ao_rays(points, settings, s.size, {2, 0, 0, 1});
    return s;
}

std::vector<BvhTraversalRay> with_angle(const std::vector<BvhTraversalRay>& rays, float degrees) {
    const traversal::RayCone cone = traversal::ao_cone(degrees);
    std::vector<BvhTraversalRay> out = rays;
    for (auto& ray : out) {
        ray.lod_tan = cone.tan_theta;
        ray.lod_width = cone.width;
        ray.flags = cone.lod_enabled() ? (ray.flags | BVH_RAY_LOD) : (ray.flags & ~BVH_RAY_LOD);
    }
    return out;
}

}  // namespace bvhsim::bench
