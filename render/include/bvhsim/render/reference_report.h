// reference_report.h: errors of the exact and LOD renders against a converged reference
// (the exact renderer at many samples under its own seed), as stats.json's
//   reference    {spp, seed, key, reused, image}
//   vs_reference {exact, lod}: each {rmse, relmse, relmse_eps, flip_mean, mean_bias, seeds,
//                ci95 {rmse, relmse, flip_mean, mean_bias} (null for one seed)}
//   lod_bias     {spp, rmse, relmse, relmse_eps, flip_mean, mean_bias} (with a bias render)
// Errors are on linear values; mean FLIP is HDR-FLIP of the EXR files for path tracing and
// LDR-FLIP of the sRGB PNGs for AO (whose values lie in [0, 1]).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bvhsim/render/flip_metric.h"
#include "bvhsim/render/image.h"
#include "bvhsim/render/metrics.h"
#include "bvhsim/render/render_settings.h"

namespace bvhsim::render {

struct ReferenceInfo {
    int spp = 0;
    uint32_t seed = 0;
    std::string key;
    bool reused = false;  ///< read from the cache instead of rendered
};

struct ReferenceInputs {
    const Image* reference = nullptr;
    ReferenceInfo info;
    RenderMode mode = RenderMode::kAo;
    /// One image per seed; [0] is the main render (exact.exr / lod.exr of the directory).
    std::vector<const Image*> exact;
    std::vector<const Image*> lod;
    const Image* bias = nullptr;  ///< the LOD render at bias_spp, or null
    int bias_spp = 0;
};

/// The seed of the reference render when none is given: apart from the render seeds.
inline constexpr uint32_t kDefaultReferenceSeed = 0x52454631u;  // "REF1"

/// Half-width of the two-sided 95 % Student-t interval of the mean of `values` (0 for fewer
/// than two values).
double ci95_half_width(const std::vector<double>& values);

/// Writes reference.exr/png, the other seeds' images (seeds/) and lod_bias.exr/png into `dir`
/// and returns the FLIP comparison of them all against the reference (exact seeds, LOD seeds,
/// bias, in that order), for render::flip_jobs.
FlipJob write_reference_images(const ReferenceInputs& inputs, const std::filesystem::path& dir);

/// One image against another: its metrics and its mean FLIP (nullopt when FLIP did not run).
struct ImageError {
    ErrorMetrics metrics;
    std::optional<double> flip_mean;
};

/// {rmse, relmse, relmse_eps, flip_mean}: stats.json's error and noise_floor, and the fields
/// lod_bias shares with them.
nlohmann::ordered_json error_json(const ImageError& error);

/// One test image against the reference: its error and its signed mean bias.
struct ImageErrorVsReference {
    ImageError error;
    double mean_bias = 0.0;
};

/// The half-widths of the 95 % intervals of SeedErrors' means.
struct Ci95 {
    double rmse = 0.0, relmse = 0.0, mean_bias = 0.0;
    std::optional<double> flip_mean;
};

/// The mean over the seeds of one render's errors against the reference (vs_reference.exact
/// or .lod), with its 95 % interval from two seeds on.
struct SeedErrors {
    double rmse = 0.0, relmse = 0.0, relmse_eps = kRelMseEpsilon, mean_bias = 0.0;
    std::optional<double> flip_mean;  ///< nullopt unless FLIP ran for every seed
    size_t seeds = 0;
    std::optional<Ci95> ci95;  ///< nullopt for one seed
};

/// The measured errors of a comparison against its converged reference.
struct ReferenceErrors {
    ReferenceInfo info;
    SeedErrors exact, lod;
    std::optional<ImageErrorVsReference> bias;  ///< the bias render's, when there is one
    int bias_spp = 0;
};

/// The errors of the images against the reference, with the FLIP result of
/// write_reference_images' job. `warnings` gains a line when FLIP could not run.
ReferenceErrors reference_errors(const ReferenceInputs& inputs, const FlipResult& flip,
                                 std::vector<std::string>& warnings);

/// {"reference": .., "vs_reference": .., "lod_bias": ..} of stats.json (lod_bias only with a
/// bias render).
nlohmann::ordered_json reference_errors_json(const ReferenceErrors& errors);

}  // namespace bvhsim::render
