// render_report.h: one render directory (docs/cli.md): the exact, LOD and noise-floor images
// (EXR linear + PNG sRGB), the node-visit heatmaps on one scale shared by exact and LOD,
// difference and FLIP images, and stats.json with the stable keys
//   exact / lod: box_fetches, tri_fetches, range_fetches, proxies, proxy_passes,
//                coverage_reads, rays, traversal_seconds, by_ray_type
//   error / noise_floor: rmse, relmse, relmse_eps, flip_mean
//   reference / vs_reference / lod_bias: with a converged reference (reference_report.h)
// plus settings, scene, relative costs, heatmap scales and image paths.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "bvhsim/render/metrics.h"
#include "bvhsim/render/reference_report.h"
#include "bvhsim/render/renderers.h"
#include "bvhsim/scene/scene.h"

namespace bvhsim::render {

struct RenderComparison {
    std::string scene;
    size_t triangles = 0;
    std::string backend;
    RenderSettings settings;  ///< of the LOD render (exact = the same at T = 0)
    uint32_t noise_seed = 0;
    const RenderResult* exact = nullptr;
    const RenderResult* lod = nullptr;
    const RenderResult* noise = nullptr;
    size_t area_sampler_bytes = 0;  ///< memory of the area-weighted sampler, 0 when unused
    nlohmann::ordered_json view;    ///< {name, eye, target, fov_degrees}; null: not written
    /// With a converged reference: its errors join the stats (render/reference_report.h).
    const ReferenceInputs* reference = nullptr;
    /// The variants exact and lod were also timed with (their sensitivity_cycles), or null.
    const std::vector<timing::SensitivityVariant>* sensitivity = nullptr;
    /// What lights the scene (stats.json "lights"): its placed KHR_lights_punctual lights and
    /// its emissive triangles.
    size_t punctual_lights = 0, emissive_triangles = 0;
    std::string bvh_format = "radv";  ///< bvh::format_name of the node image
};

/// The scene's light counts, for RenderComparison.
void count_lights(const scene::Scene& scene, RenderComparison& comparison);

/// The seed of the noise-floor render: another seed, the same everything else.
uint32_t noise_floor_seed(uint32_t seed);

/// The exact render's settings for a LOD render's settings (T = 0).
RenderSettings exact_settings(RenderSettings settings);

/// Error of a test image against a reference, with mean FLIP filled in from outside.
nlohmann::ordered_json error_json(const ErrorMetrics& metrics, std::optional<double> flip);

/// Writes everything into `dir` (an existing, empty staging folder) and returns the stats
/// (also written as dir/stats.json). `warnings` collects what could not be computed.
nlohmann::ordered_json write_render_report(const RenderComparison& comparison,
                                           const std::filesystem::path& dir);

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
