// comparison_errors.h: the measured errors of one comparison (stats.json's error, noise_floor
// and, with a converged reference, reference / vs_reference / lod_bias), as values: the
// metrics step of the report, apart from writing files and from JSON.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bvhsim/render/flip_metric.h"
#include "bvhsim/render/reference_report.h"
#include "bvhsim/render/render_comparison.h"

namespace bvhsim::render {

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

}  // namespace bvhsim::render
