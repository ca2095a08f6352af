// sweep_table.h: the rows of `bvhsim sweep`'s table (one per LOD render, flattened from its
// stats.json) and the table's CSV and JSON files (docs/cli.md §2). The columns are declared
// once, in sweep_table.cpp; new columns are appended, none is renamed.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace bvhsim::cli {

/// The row of one render: the stable columns, from the render's stats.json.
nlohmann::ordered_json make_row(const nlohmann::ordered_json& stats, const std::string& run_dir);

/// A cell as CSV text: empty for null, strings bare, numbers as JSON writes them.
std::string csv_cell(const nlohmann::ordered_json& value);

/// Writes dir/table.json (meta + "columns" + "rows") and dir/table.csv.
void write_tables(const std::filesystem::path& dir, const nlohmann::ordered_json& meta,
                  const nlohmann::ordered_json& rows);

}  // namespace bvhsim::cli
