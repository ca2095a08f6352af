// The sweep's one column table (study/sweep_schema.h) against real stats.json files (LOD renders
// of loft at 32x18, T = 30: AO under the dither policy, path tracing under the coverage policy,
// each with timing, a reference, K = 2 seeds, a bias render and the sensitivity band): every
// declared column is in the row, no other key is, each reader finds its value, and the row
// conforms to the SweepRow shape.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bvhsim/render/render_schema.h"
#include "bvhsim/study/sweep_schema.h"
#include "bvhsim/study/sweep_table.h"
#include "bvhsim/timing/timing_schema.h"

namespace bvhsim::study {
namespace {

using Json = nlohmann::ordered_json;

Json fixture(const std::string& name) {
    std::ifstream in(std::string(BVHSIM_SOURCE_DIR) + "/tests/data/study/" + name);
    return Json::parse(in);
}

std::set<std::string> keys_of(const Json& row) {
    std::set<std::string> keys;
    for (const auto& item : row.items()) keys.insert(item.key());
    return keys;
}

std::set<std::string> null_columns(const Json& row) {
    std::set<std::string> out;
    for (const auto& item : row.items())
        if (item.value().is_null()) out.insert(item.key());
    return out;
}

const std::set<std::string> kAoOnly = {"ao_length",
                                       "rays_ao_exact",
                                       "fetches_ao_exact",
                                       "fetches_ao_lod",
                                       "relative_fetches_ao",
                                       "cycles_ao_exact",
                                       "cycles_ao_lod",
                                       "relative_cycles_ao",
                                       "ao_miss_fraction",
                                       "ao_miss_fraction_lod",
                                       "node_reads_ao_exact",
                                       "node_reads_ao_lod",
                                       "relative_node_reads_ao"};

TEST(SweepColumns, EveryDeclaredColumnIsInTheRowAndNoOtherKey) {
    const std::vector<std::string>& columns = sweep_columns();
    const std::set<std::string> declared(columns.begin(), columns.end());
    ASSERT_EQ(declared.size(), columns.size()) << "a column is declared twice";
    for (const char* name : {"loft_ao_stats.json", "loft_pt_stats.json"}) {
        const Json row = make_row(fixture(name), "runs/cell");
        EXPECT_EQ(keys_of(row), declared) << name;
        EXPECT_EQ(row.size(), columns.size()) << name;
    }
}

TEST(SweepColumns, EachReaderFindsItsValueInARealStatsFile) {
    const Json ao = make_row(fixture("loft_ao_stats.json"), "runs/ao");
    const Json pt = make_row(fixture("loft_pt_stats.json"), "runs/pt");
    // AO: no shadow cone, and bounces 2 and deeper have no dispatch.
    EXPECT_EQ(null_columns(ao),
              (std::set<std::string>{"shadow_cone", "relative_cycles_bounce2",
                                     "relative_cycles_bounce3", "relative_cycles_bounce4plus"}));
    // Path tracing: every column but the AO rays'.
    EXPECT_EQ(null_columns(pt), kAoOnly);
    EXPECT_EQ(ao["run_dir"], "runs/ao");
    EXPECT_EQ(pt["shadow_cone"], "exact");
    EXPECT_EQ(ao["lod_policy"], "dither:spread=0.5");
    EXPECT_EQ(ao["bvh_format"], "radv");
}

TEST(SweepColumns, MemoryColumnsReadEachRendersMemory) {
    const Json stats = fixture("loft_pt_stats.json");
    const Json row = make_row(stats, "runs/pt");
    const Json& exact = stats["exact"]["memory"];
    const Json& lod = stats["lod"]["memory"];
    EXPECT_EQ(row["node_bytes_per_ray_exact"], exact["node_bytes_per_ray"]);
    EXPECT_EQ(row["node_bytes_per_ray_lod"], lod["node_bytes_per_ray"]);
    EXPECT_EQ(row["dram_bytes_per_ray_exact"], exact["dram_bytes_per_ray"]);
    EXPECT_EQ(row["dram_bytes_per_ray_lod"], lod["dram_bytes_per_ray"]);
    EXPECT_DOUBLE_EQ(row["relative_node_bytes"].get<double>(),
                     lod["node_bytes"].get<double>() / exact["node_bytes"].get<double>());
    EXPECT_NE(row["node_bytes_per_ray_exact"], row["node_bytes_per_ray_lod"]);
}

TEST(SweepColumns, CoverageColumnsReadTheLodRendersCounts) {
    const Json stats = fixture("loft_pt_stats.json");
    const Json row = make_row(stats, "runs/pt");
    EXPECT_EQ(row["lod_policy"], "coverage:miss=pass");
    EXPECT_GT(row["proxy_passes_lod"].get<int64_t>(), 0);
    EXPECT_EQ(row["proxy_passes_lod"], stats["lod"]["proxy_passes"]);
    EXPECT_EQ(row["coverage_reads_lod"], stats["lod"]["coverage_reads"]);
    EXPECT_NE(row["proxy_passes_lod"], row["coverage_reads_lod"]);
    Json older = stats;  // written before the coverage policy
    older["lod"].erase("proxy_passes");
    older["lod"].erase("coverage_reads");
    const Json old_row = make_row(older, "runs/pt");
    EXPECT_TRUE(old_row["proxy_passes_lod"].is_null());
    EXPECT_TRUE(old_row["coverage_reads_lod"].is_null());
}

const SweepColumn& column_named(const std::string& name) {
    for (const SweepColumn& column : sweep_column_table())
        if (column.field.name == name) return column;
    throw std::invalid_argument("no column " + name);
}

// Counts of instructions and reads are not called fetches: each *fetches* column has its
// correctly named column after every older one, with the same value, and is marked deprecated.
TEST(SweepColumns, RenamedCountColumnsCarryTheOldValuesAndDeprecateTheOld) {
    const std::vector<std::string>& columns = sweep_columns();
    const Json stats = fixture("loft_ao_stats.json");
    const Json row = make_row(stats, "runs/ao");
    std::vector<std::string> renamed;
    size_t first_new = columns.size();
    for (size_t i = 0; i < columns.size(); ++i) {
        const SweepColumn& column = column_named(columns[i]);
        if (column.replaces.empty()) continue;
        first_new = std::min(first_new, i);
        const SweepColumn& old = column_named(column.replaces);
        renamed.push_back(old.field.name);
        EXPECT_NE(old.field.name.find("fetches"), std::string::npos) << old.field.name;
        EXPECT_EQ(column.field.name.find("fetch"), std::string::npos) << column.field.name;
        EXPECT_EQ(old.field.deprecated, column.field.name);
        EXPECT_EQ(column.field.deprecated, "");
        EXPECT_EQ(column.field.unit, old.field.unit);
        EXPECT_EQ(row[column.field.name], row[old.field.name]) << column.field.name;
        EXPECT_FALSE(row[column.field.name].is_null()) << column.field.name;
    }
    EXPECT_EQ(columns.size() - first_new, renamed.size()) << "the new columns are appended";
    EXPECT_EQ(columns[first_new - 1], "coverage_reads_lod");
    int counts_named_fetches = 0;  // every column that calls a count fetches has its new name
    for (const std::string& name : columns)
        counts_named_fetches += name.find("fetches") != std::string::npos;
    EXPECT_EQ(renamed.size(), counts_named_fetches);
    EXPECT_EQ(renamed.size(), 11u);
    EXPECT_EQ(row["box_instructions_exact"], stats["exact"]["box_instructions"]);
    EXPECT_EQ(row["range_reads_lod"], stats["lod"]["range_reads"]);
    EXPECT_EQ(row["node_reads_ao_lod"], stats["lod"]["by_ray_type"]["ao"]["node_reads"]);
    EXPECT_EQ(column_named("relative_node_reads").replaces, "relative_fetches");
    EXPECT_NE(row["box_instructions_exact"], row["box_instructions_lod"]);
}

TEST(SweepColumns, StatsBeforeFormatsAndPoliciesReadRadvAndPaper) {
    Json stats = fixture("loft_ao_stats.json");
    stats.erase("bvh_format");
    stats["settings"].erase("lod_policy");
    const Json row = make_row(stats, "runs/old");
    EXPECT_EQ(row["bvh_format"], "radv");
    EXPECT_EQ(row["lod_policy"], "paper");
}

TEST(SweepColumns, RowsConformToTheSweepRowShape) {
    stats::Registry registry;
    timing::add_timing_shapes(registry);
    render::add_render_shapes(registry);
    add_sweep_shapes(registry);
    for (const char* name : {"loft_ao_stats.json", "loft_pt_stats.json"}) {
        const Json row = make_row(fixture(name), "runs/cell");
        EXPECT_EQ(registry.violations(row, "SweepRow"), std::vector<std::string>{}) << name;
    }
}

// The columns keep the declaration order; table.json's row objects put each interval right
// behind its metric, as they always have.
TEST(SweepColumns, IntervalsFollowTheirMetricInTheRowObject) {
    const Json row = make_row(fixture("loft_ao_stats.json"), "runs/cell");
    std::vector<std::string> keys;
    for (const auto& item : row.items()) keys.push_back(item.key());
    const auto at = [&](const std::vector<std::string>& list, const std::string& key) {
        return std::find(list.begin(), list.end(), key) - list.begin();
    };
    const std::vector<std::string>& columns = sweep_columns();
    EXPECT_EQ(at(keys, "exact_ref_rmse_ci95"), at(keys, "exact_ref_rmse") + 1);
    EXPECT_EQ(at(keys, "lod_ref_mean_bias_ci95"), at(keys, "lod_ref_mean_bias") + 1);
    EXPECT_EQ(at(columns, "exact_ref_rmse_ci95"), at(columns, "exact_ref_mean_bias") + 1);
    for (const SweepColumn& column : sweep_column_table()) {
        if (column.json_after.empty()) continue;
        EXPECT_LT(at(columns, column.json_after), at(columns, column.field.name))
            << column.field.name << " follows a later or undeclared column";
    }
}

}  // namespace
}  // namespace bvhsim::study
