// sweep_table.h: the rows of `bvhsim sweep`'s table (one per LOD render, flattened from its
// stats.json), the table's CSV and JSON files (docs/cli.md §2), and the per-cell records the
// table is assembled from (docs/cli.md §4). The columns, and how each is read, are declared
// once, in study/sweep_schema.h's column table; new columns are appended, none is renamed.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace bvhsim::study {

/// The row of one render: every column of sweep_column_table(), read from the render's
/// stats.json (null where it did not measure one), keyed in table.json's order.
nlohmann::ordered_json make_row(const nlohmann::ordered_json& stats, const std::string& run_dir);

/// A cell as CSV text: empty for null, strings bare, numbers as JSON writes them.
std::string csv_cell(const nlohmann::ordered_json& value);

/// Writes dir/table.json (meta + "columns" + "rows") and dir/table.csv, each through a
/// temporary file and a rename. A row without some column (recorded before it was added) has
/// it as null in both.
void write_tables(const std::filesystem::path& dir, const nlohmann::ordered_json& meta,
                  nlohmann::ordered_json rows);

/// Where a cell's record lives under a sweep's output directory: cells/<key>/row.json.
std::filesystem::path cell_record_path(const std::filesystem::path& dir, const std::string& key);

/// Writes a cell's record ({format, key, name, backend, shared, row}) to its path, through a
/// temporary file and a rename. Throws std::runtime_error with one line when it cannot.
void write_cell_record(const std::filesystem::path& dir, const nlohmann::ordered_json& record);

/// The record of the cell `key` (run directory `name`, for the message) under `dir`; throws
/// std::invalid_argument when it is missing, unreadable or another cell's.
nlohmann::ordered_json read_cell_record(const std::filesystem::path& dir, const std::string& key,
                                        const std::string& name);

}  // namespace bvhsim::study
