// sweep_schema.h: the sweep table's columns, each registered once with its type, unit and
// meaning (docs/conventions.md §4): the table's column order, its CSV header, `bvhsim schema`
// (docs/schema.json) and the report scripts' checks all read them from here.
#pragma once

#include <string>
#include <vector>

#include "bvhsim/stats/schema.h"

namespace bvhsim::study {

/// Registers "SweepRow" (one row, its fields in column order) and "SweepTable" (table.json).
/// Needs the render shapes ("RenderSettings") in the registry first.
void add_sweep_shapes(stats::Registry& registry);

/// The table's columns in order: the field names of "SweepRow".
const std::vector<std::string>& sweep_columns();

}  // namespace bvhsim::study
