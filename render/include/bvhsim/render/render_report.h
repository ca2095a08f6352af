// render_report.h: one render directory (docs/cli.md): the exact, LOD and noise-floor images
// (EXR linear + PNG sRGB), the node-visit heatmaps on one scale shared by exact and LOD,
// difference and FLIP images, and stats.json with the stable keys
//   exact / lod: box_fetches, tri_fetches, range_fetches, proxies, proxy_passes,
//                coverage_reads, rays, traversal_seconds, by_ray_type
//   error / noise_floor: rmse, relmse, relmse_eps, flip_mean
//   reference / vs_reference / lod_bias: with a converged reference (reference_report.h)
// plus settings, scene, relative costs, heatmap scales and image paths. The report is made in
// steps: the image files (render_images.h), FLIP of them, the metrics (comparison_errors.h),
// then the stats from those values.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "bvhsim/render/comparison_errors.h"
#include "bvhsim/render/render_comparison.h"
#include "bvhsim/render/render_images.h"
#include "bvhsim/scene/scene.h"

namespace bvhsim::render {

/// The scene's light counts, for RenderComparison.
void count_lights(const scene::Scene& scene, RenderComparison& comparison);

/// The seed of the noise-floor render: another seed, the same everything else.
uint32_t noise_floor_seed(uint32_t seed);

/// The exact render's settings for a LOD render's settings (T = 0).
RenderSettings exact_settings(RenderSettings settings);

/// What write_render_report made: the stats (also dir/stats.json) and the measured errors
/// they were written from.
struct RenderReport {
    nlohmann::ordered_json stats;
    ComparisonErrors errors;
};

/// The report of a comparison in three steps: the image files (write_render_images), FLIP of
/// them (flip_jobs) and the metrics (measure_errors), then stats.json. `dir` is an existing,
/// empty staging folder.
RenderReport write_render_report(const RenderComparison& comparison,
                                 const std::filesystem::path& dir);

/// stats.json's object of a comparison from its written images and measured errors.
nlohmann::ordered_json render_stats_json(const RenderComparison& comparison,
                                         const RenderImages& images,
                                         const ComparisonErrors& errors);

/// The top-level "timing" object of stats.json: the modeled machine (gpu_scale, compute_units,
/// shader_arrays, wave_slots, dram_bandwidth_gb_per_s), dispatch, caches, dispatches and the
/// configuration, from the exact (and LOD) frames.
nlohmann::ordered_json timing_json(const timing::TimingReport& exact,
                                   const timing::TimingReport* lod);

/// timing.by_bounce of stats.json: per bounce index b (path tracing: bounce b's rays, the camera
/// rays at b = 0, and its shadow rays; AO: 0 the camera rays, 1 the AO rays), {bounce,
/// cycles_exact, cycles_lod, relative_cycles, rays_exact, rays_lod}; the cycles of every
/// bounce sum to the frame's.
nlohmann::ordered_json by_bounce_json(const RenderResult& exact, const RenderResult& lod);

/// The "sensitivity" object of stats.json (timing::sensitivity_json of the two frames), or
/// null unless both renders were timed with every variant.
nlohmann::ordered_json sensitivity_json(const RenderComparison& comparison);

/// The settings as JSON (for stats.json and the sweep tables).
nlohmann::ordered_json settings_json(const RenderSettings& settings);

/// A view as stats.json and the other reports write it: {name, eye, target, fov_degrees}.
nlohmann::ordered_json view_json(const scene::View& view);

}  // namespace bvhsim::render
