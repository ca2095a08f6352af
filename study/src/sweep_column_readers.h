// sweep_column_readers.h (study-internal): how the sweep table's columns read a render's
// stats.json, and the topic groups of study/sweep_schema.h's one column table, in column order.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "bvhsim/study/sweep_schema.h"

namespace bvhsim::study::column_readers {

using Json = nlohmann::ordered_json;
using Reader = std::function<Json(const RowSource&)>;

// Measured quantities are null where the render did not measure them (no timing model, no
// reference, path tracing for the AO columns).
inline const stats::FieldType kCount = stats::integer(true);
inline const stats::FieldType kValue = stats::number(true);
inline const stats::FieldType kName = stats::text(true);

/// The value at `path` under `root` (object keys joined by '/', "exact/by_ray_type/ao/rays"),
/// or null where a key is missing.
Json lookup(const Json& root, std::string_view path);

/// num / den, or null unless both are numbers and den > 0.
Json ratio_or_null(const Json& num, const Json& den);

/// Reads the stats value at `path`.
Reader at(std::string path);
/// Reads the stats value at `path`, or `fallback` where it is missing or null (stats written
/// before the key existed).
Reader at_or(std::string path, std::string fallback);
/// The ratio of the stats values at `num` and `den` (ratio_or_null).
Reader ratio(std::string num, std::string den);
/// `read` for an AO render, null for path tracing.
Reader ao_only(Reader read);
/// `read` for path tracing, null for an AO render.
Reader pt_only(Reader read);

// The topic groups, in column order (sweep_schema.cpp joins them).
std::vector<SweepColumn> setting_columns();
std::vector<SweepColumn> cost_columns();
std::vector<SweepColumn> error_columns();
std::vector<SweepColumn> ao_columns();
std::vector<SweepColumn> reference_columns();
std::vector<SweepColumn> regime_columns();
std::vector<SweepColumn> format_columns();
std::vector<SweepColumn> memory_columns();
std::vector<SweepColumn> coverage_columns();

/// (old, new): the columns whose names call counts of instructions and reads "fetches", and
/// the correctly named column appended for each (docs/conventions.md §4).
const std::vector<std::pair<std::string, std::string>>& renamed_columns();

}  // namespace bvhsim::study::column_readers
