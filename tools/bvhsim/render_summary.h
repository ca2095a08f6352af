// render_summary.h: what `bvhsim render` prints without --json: the rays, the costs of exact and
// LOD, the errors and, with a reference, the errors against it, all from the typed result: the
// costs through the render field tables that also write stats.json (render/render_fields.h),
// the errors from the report's metrics step (render/comparison_errors.h).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "bvhsim/render/render_report.h"

namespace bvhsim::cli {

/// The summary's lines (standard output) of `comparison`, whose measured errors are `errors`.
std::string render_summary(const render::RenderComparison& comparison,
                           const render::ComparisonErrors& errors);

/// The report's warnings on stderr, one "warning: ..." line each.
void print_render_warnings(const nlohmann::ordered_json& stats);

/// What `bvhsim render` prints: stats.json with `json`, else the summary and the warnings.
void print_render_result(const nlohmann::ordered_json& stats, const std::string& summary,
                         bool json);

}  // namespace bvhsim::cli
