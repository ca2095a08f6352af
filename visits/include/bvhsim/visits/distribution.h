// distribution.h: summaries of a sample (mean and nearest-rank percentiles) for the report.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

namespace bvhsim::visits {

/// {count, mean, min, p10, p50, p90, p99, max}; NaN values are left out; an empty sample
/// gives count 0 and nulls. Sorts `values`.
nlohmann::ordered_json distribution_json(std::vector<double>& values);

/// Nearest-rank percentile of sorted values (p in [0, 1]).
double percentile(const std::vector<double>& sorted, double p);

}  // namespace bvhsim::visits
