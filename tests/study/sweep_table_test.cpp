// The sweep table's files and the cells' records (study/sweep_table.h): CSV cells, the header
// from the declared columns, and records written whole and read back only when they are the
// named cell's.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bvhsim/study/sweep_schema.h"
#include "bvhsim/study/sweep_table.h"

namespace bvhsim::study {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(BVHSIM_BINARY_DIR) / "test_tmp" / "study" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string read(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

TEST(SweepTable, CsvCells) {
    EXPECT_EQ(csv_cell(Json(nullptr)), "");
    EXPECT_EQ(csv_cell(Json("cornell")), "cornell");
    EXPECT_EQ(csv_cell(Json(0.25)), "0.25");
    EXPECT_EQ(csv_cell(Json(7)), "7");
    EXPECT_EQ(csv_cell(Json(true)), "true");
}

TEST(SweepTable, TablesCarryTheDeclaredColumns) {
    const fs::path dir = scratch("tables");
    const auto& columns = sweep_columns();
    ASSERT_GT(columns.size(), 2u);
    Json row = Json::object();
    row[columns[0]] = "a";
    row[columns[1]] = 2;
    write_tables(dir, {{"backend", "cpu"}}, Json::array({row}));
    const std::string csv = read(dir / "table.csv");
    std::string header;
    for (size_t i = 0; i < columns.size(); ++i) header += (i ? "," : "") + columns[i];
    EXPECT_EQ(csv.substr(0, csv.find('\n')), header);
    const std::string line = csv.substr(csv.find('\n') + 1);
    EXPECT_EQ(line, "a,2" + std::string(columns.size() - 2, ',') + "\n");
    const Json table = Json::parse(read(dir / "table.json"));
    EXPECT_EQ(table["backend"], "cpu");
    EXPECT_EQ(table["columns"].size(), columns.size());
    EXPECT_EQ(table["rows"][0][columns[1]], 2);
    // A row recorded before the last columns (the coverage counts) has them as null.
    ASSERT_TRUE(table["rows"][0].contains("coverage_reads_lod"));
    EXPECT_TRUE(table["rows"][0]["coverage_reads_lod"].is_null());
}

// A row recorded before the correctly named count columns reads each from the deprecated column
// it replaces (and null where that is missing too).
TEST(SweepTable, RowsBeforeTheRenamedColumnsReadThemFromTheOldOnes) {
    const fs::path dir = scratch("renamed");
    const Json row = {{"relative_fetches", 0.75}, {"box_fetches_exact", 12}};
    write_tables(dir, {{"backend", "cpu"}}, Json::array({row}));
    const Json written = Json::parse(read(dir / "table.json"))["rows"][0];
    EXPECT_EQ(written["relative_node_reads"], 0.75);
    EXPECT_EQ(written["box_instructions_exact"], 12);
    EXPECT_EQ(written["relative_fetches"], 0.75);
    EXPECT_TRUE(written["node_reads_lod"].is_null());
    const Json fresh = {{"relative_fetches", 0.75}, {"relative_node_reads", 0.5}};
    write_tables(dir, {{"backend", "cpu"}}, Json::array({fresh}));
    EXPECT_EQ(Json::parse(read(dir / "table.json"))["rows"][0]["relative_node_reads"], 0.5);
}

TEST(SweepTable, RecordsRoundTripAndOnlyTheNamedCellsAreRead) {
    const fs::path dir = scratch("records");
    const std::string key(32, 'a'), other(32, 'b');
    const Json record = {{"format", 1},
                         {"key", key},
                         {"name", "run"},
                         {"backend", "cpu"},
                         {"shared", Json::object()},
                         {"row", {{"x", 1}}}};
    write_cell_record(dir, record);
    EXPECT_EQ(cell_record_path(dir, key), dir / "cells" / key / "row.json");
    EXPECT_EQ(read_cell_record(dir, key, "run"), record);
    EXPECT_THROW(read_cell_record(dir, other, "run"), std::invalid_argument);  // missing
    fs::create_directories(cell_record_path(dir, other).parent_path());
    fs::copy_file(cell_record_path(dir, key), cell_record_path(dir, other));
    EXPECT_THROW(read_cell_record(dir, other, "run"), std::invalid_argument);    // another's
    std::ofstream(cell_record_path(dir, key)) << "{\"key\": \"" << key << "\"";  // cut short
    EXPECT_THROW(read_cell_record(dir, key, "run"), std::invalid_argument);
}

}  // namespace
}  // namespace bvhsim::study
