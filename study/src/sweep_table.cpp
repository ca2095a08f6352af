#include "bvhsim/study/sweep_table.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "bvhsim/render/output_dir.h"
#include "bvhsim/study/sweep_schema.h"

namespace bvhsim::study {
namespace {

using Json = nlohmann::ordered_json;

// The columns in the order table.json's row objects list them: the column order, with each
// column that names a json_after moved right behind that column.
const std::vector<const SweepColumn*>& json_order() {
    static const std::vector<const SweepColumn*> order = [] {
        std::vector<const SweepColumn*> out;
        const std::vector<SweepColumn>& table = sweep_column_table();
        for (const SweepColumn& column : table) {
            if (!column.json_after.empty()) continue;
            out.push_back(&column);
            for (const SweepColumn& follower : table)
                if (follower.json_after == column.field.name) out.push_back(&follower);
        }
        return out;
    }();
    return order;
}

}  // namespace

nlohmann::ordered_json make_row(const nlohmann::ordered_json& stats, const std::string& run_dir) {
    const RowSource source{stats, run_dir};
    Json row = Json::object();
    for (const SweepColumn* column : json_order()) row[column->field.name] = column->read(source);
    return row;
}

std::string csv_cell(const nlohmann::ordered_json& value) {
    if (value.is_null()) return "";
    if (value.is_string()) return value.get<std::string>();
    return value.dump();
}

void write_tables(const std::filesystem::path& dir, const nlohmann::ordered_json& meta,
                  nlohmann::ordered_json rows) {
    nlohmann::ordered_json table = meta;
    const std::vector<std::string>& columns = sweep_columns();
    // A row recorded before its last columns existed (appended without a new cell format)
    // reads a renamed column from the column it replaces and any other as null.
    for (auto& row : rows)
        for (const SweepColumn& column : sweep_column_table()) {
            const std::string& name = column.field.name;
            if (row.contains(name)) continue;
            const bool renamed = !column.replaces.empty() && row.contains(column.replaces);
            row[name] = renamed ? Json(row[column.replaces]) : Json(nullptr);
        }
    table["columns"] = columns;
    table["rows"] = rows;
    render::write_file_atomically(dir / "table.json", table.dump(2) + '\n');
    std::ostringstream csv;
    for (size_t i = 0; i < columns.size(); ++i) csv << (i ? "," : "") << columns[i];
    csv << '\n';
    for (const auto& row : rows) {
        for (size_t i = 0; i < columns.size(); ++i)
            csv << (i ? "," : "") << csv_cell(row[columns[i]]);
        csv << '\n';
    }
    render::write_file_atomically(dir / "table.csv", csv.str());
}

std::filesystem::path cell_record_path(const std::filesystem::path& dir, const std::string& key) {
    return dir / "cells" / key / "row.json";
}

void write_cell_record(const std::filesystem::path& dir, const nlohmann::ordered_json& record) {
    const auto file = cell_record_path(dir, record["key"].get<std::string>());
    std::error_code error;
    std::filesystem::create_directories(file.parent_path(), error);
    if (error) throw std::runtime_error("cannot create " + file.parent_path().string());
    render::write_file_atomically(file, record.dump(2) + '\n');
}

nlohmann::ordered_json read_cell_record(const std::filesystem::path& dir, const std::string& key,
                                        const std::string& name) {
    const auto file = cell_record_path(dir, key);
    std::ifstream in(file);
    if (!in)
        throw std::invalid_argument("cell " + name + " (" + key + ") has no result in " +
                                    (dir / "cells").string() + " (run it with --cell " + key + ")");
    const auto record = nlohmann::ordered_json::parse(in, nullptr, false);
    if (record.is_discarded() || !record.is_object() || record.value("key", "") != key ||
        !record.contains("row") || !record["row"].is_object() || !record.contains("backend"))
        throw std::invalid_argument("cell " + name + " (" + key + "): " + file.string() +
                                    " is not a complete cell record");
    return record;
}

}  // namespace bvhsim::study
