// sweep_schema.h: the sweep table's columns, each declared once with its type, unit, meaning
// and how it is read from a render's stats.json (docs/conventions.md §4): the SweepRow shape
// (`bvhsim schema`, docs/schema.json), the table's column order and CSV header, and the rows
// themselves (study/sweep_table.h) all come from that one table. A new column is one entry.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bvhsim/stats/schema.h"

namespace bvhsim::study {

/// What a column is read from: one LOD render's stats.json and its run directory (relative to
/// the table's directory).
struct RowSource {
    const nlohmann::ordered_json& stats;
    const std::string& run_dir;
};

/// One column of the sweep table: its field (name, type, unit, meaning) and its reader.
struct SweepColumn {
    stats::Field field;
    /// The cell's value; null where the render did not measure it.
    std::function<nlohmann::ordered_json(const RowSource&)> read;
    /// Set: table.json's row objects write this key right after the column `json_after` (the
    /// 95 % intervals follow their metric there), while the column order (CSV, schema) keeps
    /// the declaration order. Those objects predate the column order, and table.json keeps
    /// its bytes.
    std::string json_after = {};
    /// Set: the column is the correctly named copy of the older column `replaces` (the same
    /// reader and value), which is kept and marked deprecated; rows recorded before this
    /// column existed read its value from that one.
    std::string replaces = {};
};

/// Every column, in column order (the order never changes; new columns are appended).
const std::vector<SweepColumn>& sweep_column_table();

/// Registers "SweepRow" (one row, its fields in column order) and "SweepTable" (table.json).
/// Needs the render shapes ("RenderSettings") in the registry first.
void add_sweep_shapes(stats::Registry& registry);

/// The table's columns in order: the field names of "SweepRow".
const std::vector<std::string>& sweep_columns();

}  // namespace bvhsim::study
