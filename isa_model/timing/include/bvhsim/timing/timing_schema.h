// timing_schema.h: the fields of the timing model's JSON (TimingReport::to_json,
// compare_reports, sensitivity_json, regime_json, TimingConfig::to_json), each with its unit and
// meaning, registered once in a stats::Registry (bvhsim/stats/schema.h).
#pragma once

#include "bvhsim/stats/schema.h"

namespace bvhsim::timing {

/// Adds the shapes TimingConfig, TimingReport (with its parts), TimingRegime,
/// TimingComparison and SensitivityBand (with SensitivityVariant).
void add_timing_shapes(stats::Registry& registry);

}  // namespace bvhsim::timing
