// Built scenes and ray batches shared by the traversal tests (built once per process).
#pragma once

#include <map>
#include <memory>
#include <string>

#include "bvhsim/bvh/build_bvh.h"
#include "bvhsim/scene/builtin_scenes.h"
#include "bvhsim/traversal/ray_batches.h"
#include "bvhsim/traversal/traversal_backend.h"

namespace bvhsim::traversal::test {

struct BuiltScene {
    scene::Scene scene;
    bvh::BvhImage image;
    float size = 1.0f;  // bounding-box diagonal
    NodeImageView view() const { return {image.words, BVH_NODE_BOX32, image.coverage}; }
};

inline const BuiltScene& built_scene(const std::string& name,
                                     const bvh::NodeFormat& format = bvh::radv_format()) {
    static std::map<std::string, std::unique_ptr<BuiltScene>> cache;
    auto& entry = cache[name + "/" + bvh::format_name(format)];
    if (!entry) {
        entry = std::make_unique<BuiltScene>();
        entry->scene = scene::find_builtin_scene(name)->generate();
        bvh::BuildConfig config;
        config.format = format;
        config.coverage_table = true;  // the coverage policy's tests read it
        entry->image = bvh::build_bvh(entry->scene, config).image;
        const scene::Bounds bounds = scene::scene_bounds(entry->scene);
        entry->size = glm::length(bounds.extent());
    }
    return *entry;
}

inline TraversalResult trace(const std::string& backend, const BuiltScene& built,
                             std::span<const BvhTraversalRay> rays, bool streams = false,
                             uint32_t stack_limit = BVH_TRAVERSAL_STACK_CAPACITY) {
    static std::map<std::string, std::unique_ptr<TraversalBackend>> backends;
    auto& b = backends[backend];
    if (!b) b = make_backend(backend);
    TraversalOptions options;
    options.record_streams = streams;
    options.stack_limit = stack_limit;
    TraversalResult result;
    b->trace(built.view(), rays, options, result);
    return result;
}

inline std::vector<BvhTraversalRay> camera_batch(const BuiltScene& built, int width = 64,
                                                 int height = 48) {
    return traversal::camera_rays(built.scene.camera, width, height, {1, 0, 0, 0});
}

// AO rays from the camera rays' exact hits, at half-angle `angle_degrees`.
inline std::vector<BvhTraversalRay> ao_batch(const BuiltScene& built, float angle_degrees,
                                             float length_fraction = 0.1f, int width = 64,
                                             int height = 48) {
    const auto camera = camera_batch(built, width, height);
    const TraversalResult hits = trace("cpu", built, camera);
    std::vector<traversal::SurfacePoint> points;
    for (size_t i = 0; i < camera.size(); ++i)
        points.push_back(
            traversal::surface_point(built.scene, built.image, camera[i], hits.hits[i]));
    traversal::AoSettings settings;
    settings.rays_per_hit = 2;
    settings.length = length_fraction * built.size;
    settings.angle_degrees = angle_degrees;
    return traversal::ao_rays(points, settings, built.size, {2, 0, 0, 1});
}

// Rays between random points of the scene's bounds, closest-hit.
std::vector<BvhTraversalRay> random_batch(const BuiltScene& built, size_t count, uint32_t seed,
                                          float lod_tan = 0.0f);

}  // namespace bvhsim::traversal::test
