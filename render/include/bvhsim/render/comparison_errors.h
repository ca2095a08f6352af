// comparison_errors.h: the measured errors of one comparison (stats.json's error, noise_floor
// and, with a converged reference, reference / vs_reference / lod_bias), as values: the
// metrics step of the report, apart from writing files and from JSON.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bvhsim/render/flip_metric.h"
#include "bvhsim/render/metrics.h"
#include "bvhsim/render/reference_report.h"
#include "bvhsim/render/render_comparison.h"

namespace bvhsim::render {

/// One image against another with the same reference role: its metrics and its mean FLIP
/// (nullopt when FLIP did not run).
struct ImageError {
    ErrorMetrics metrics;
    std::optional<double> flip_mean;
};

struct ComparisonErrors {
    ImageError lod;                            ///< LOD against exact, the same random numbers
    ImageError noise_floor;                    ///< exact against exact under another seed
    std::optional<ReferenceErrors> reference;  ///< with a converged reference
    std::vector<std::string> warnings;         ///< what could not be measured, and why
};

/// The errors of the comparison's images, with the FLIP results of write_render_images' jobs
/// (in their order).
ComparisonErrors measure_errors(const RenderComparison& comparison,
                                const std::vector<FlipResult>& flips);

/// {rmse, relmse, relmse_eps, flip_mean} of stats.json's error and noise_floor.
nlohmann::ordered_json error_json(const ImageError& error);

}  // namespace bvhsim::render
