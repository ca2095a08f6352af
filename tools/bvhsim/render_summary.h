// render_summary.h: what `bvhsim render` prints without --json: the rays, the costs of exact and
// LOD, the errors and, with a reference, the errors against it, read from stats.json
// (render/render_report.h); the report's warnings go to stderr.
#pragma once

#include <nlohmann/json.hpp>

namespace bvhsim::cli {

void print_render_summary(const nlohmann::ordered_json& stats);

}  // namespace bvhsim::cli
