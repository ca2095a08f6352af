// build_bvh.cpp: see build_bvh.h.
#include "bvhsim/bvh/build_bvh.h"

#include <chrono>
#include <utility>

#include "bvhsim/bvh/coverage_table.h"
#include "node_image_encoder.h"
#include "paired_build.h"

namespace bvhsim::bvh {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}
}  // namespace

std::vector<Aabb> triangle_boxes(const scene::Scene& scene) {
    std::vector<Aabb> boxes(scene.triangle_count());
    for (std::size_t t = 0; t < boxes.size(); ++t) boxes[t] = triangle_box(scene, t);
    return boxes;
}

BvhBuild build_bvh(const scene::Scene& scene, const BuildConfig& config) {
    BvhBuild build;
    const Clock::time_point start = Clock::now();
    // With triangle pairs, the builder keeps each edge-sharing pair together (paired_build.h).
    BinaryBvh binary = config.format.triangle_pairs ? build_paired_binned_sah(scene, config)
                                                    : build_scene_binned_sah(scene, config);
    const Clock::time_point built = Clock::now();
    build.image = encode_node_image(std::move(binary), scene, config.threads, config.format);
    const Clock::time_point encoded = Clock::now();
    build.binary_seconds = seconds_between(start, built);
    build.encode_seconds = seconds_between(built, encoded);
    build.build_seconds = seconds_between(start, encoded);
    if (config.coverage_table) {
        build.image.coverage =
            coverage_table(build.image.words, build.image.node_bytes(), config.threads);
        build.coverage_seconds = seconds_between(encoded, Clock::now());
    }
    return build;
}

}  // namespace bvhsim::bvh
