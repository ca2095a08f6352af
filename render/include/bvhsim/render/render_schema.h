// render_schema.h: the fields of a render directory's stats.json (render_report.h), each with
// its unit and meaning, registered once in a stats::Registry (bvhsim/stats/schema.h). The
// shapes of the timing model's objects come from bvhsim/timing/timing_schema.h.
#pragma once

#include "bvhsim/stats/schema.h"

namespace bvhsim::render {

/// Adds RenderStats (the whole stats.json) and its parts; needs the timing shapes first.
void add_render_shapes(stats::Registry& registry);

/// The optional `lod_policy` field, declared once for the render settings, the timing command's
/// workload and the sweep row (absent in files from before policies: paper).
stats::Field lod_policy_field();

}  // namespace bvhsim::render
