// The coverage LOD policy end to end (docs/lod_policies.md §6): `visits`, `trace record` and
// `trace replay` carry its coverage table (visits and record build it as render does; replay
// rebuilds it from the node image), so their results are the policy's and a recorded trace
// replays bit for bit, in both node formats; stats and sweep rows carry its passes and reads.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/cli_harness.h"

namespace bvhsim::cli {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::string kRays = "--scene leaves --size 48x27 --threads 2 --lod-policy coverage";
const std::string kCoverageWorkload = kRays + " --angle 30";

Json run_json(const std::string& args) {
    const test::CommandRun run = test::run_bvhsim(args, {.timeout_s = 300});
    EXPECT_EQ(run.status, 0) << args << ": " << run.err;
    return Json::parse(run.out);
}

uint64_t depth_sum(const Json& run, const char* key) {
    uint64_t total = 0;
    for (const auto& row : run["by_depth"]) total += row[key].get<uint64_t>();
    return total;
}

TEST(CoverageCommand, VisitsReportTheProxyTestsPassesAndReadsByDepth) {
    const Json live = run_json("visits " + kCoverageWorkload + " --json");
    const Json& lod = live["lod"];
    EXPECT_EQ(lod["lod_policy"], "coverage:miss=pass");
    const Json& t = lod["totals"];
    // Foliage covers its boxes in part: some drawn proxies are passed by, and every box node
    // that drew one read the table.
    EXPECT_GT(t["proxy_passes"].get<uint64_t>(), 0u);
    EXPECT_GT(t["coverage_reads"].get<uint64_t>(), 0u);
    EXPECT_GT(t["proxies"].get<uint64_t>(), 0u);
    for (const char* key : {"lod_tests", "proxies", "proxy_passes", "coverage_reads"})
        EXPECT_EQ(depth_sum(lod, key), t[key].get<uint64_t>()) << key;
    EXPECT_EQ(live["exact"]["totals"]["coverage_reads"].get<uint64_t>(), 0u)
        << "T = 0 draws nothing";
    // The paper's rule on the same rays passes nothing by and reads no table.
    const Json paper = run_json("visits --scene leaves --size 48x27 --angle 30 --threads 2 --json");
    EXPECT_EQ(paper["lod"]["lod_policy"], "paper");
    EXPECT_EQ(paper["lod"]["totals"]["proxy_passes"].get<uint64_t>(), 0u);
    EXPECT_EQ(paper["lod"]["totals"]["coverage_reads"].get<uint64_t>(), 0u);
    EXPECT_NE(paper["lod"]["totals"]["proxies"], t["proxies"]);
    // The printed summary names the policy and its counts.
    const test::CommandRun text = test::run_bvhsim("visits " + kCoverageWorkload);
    ASSERT_EQ(text.status, 0) << text.err;
    EXPECT_NE(text.out.find("policy coverage:miss=pass: LOD tests " + t["lod_tests"].dump() +
                            ", accepted " + t["proxies"].dump() + ", passed by " +
                            t["proxy_passes"].dump()),
              std::string::npos)
        << text.out;
}

TEST(CoverageCommand, ACoverageTraceReplaysAndGivesTheLiveVisits) {
    const fs::path dir = test::scratch("coverage_command", "trace");
    const Json live = run_json("visits " + kCoverageWorkload + " --json");
    for (const char* format : {"radv", "amdvlk"}) {
        const std::string options = kCoverageWorkload + " --bvh-format " + format;
        const fs::path trace = dir / (std::string(format) + ".trace");
        ASSERT_EQ(
            test::run_bvhsim("trace record --embed-image " + options + " --out " + trace.string())
                .status,
            0)
            << format;
        const test::CommandRun replay = test::run_bvhsim("trace replay " + trace.string());
        EXPECT_EQ(replay.status, 0) << format << ": " << replay.out << replay.err;
        const test::CommandRun rebuilt =
            test::run_bvhsim("trace replay " + trace.string() + " --scene leaves");
        EXPECT_EQ(rebuilt.status, 0) << format << ": " << rebuilt.out << rebuilt.err;
        if (std::string(format) != "radv") continue;
        const fs::path exact = dir / "exact.trace";
        ASSERT_EQ(
            test::run_bvhsim("trace record --embed-image " + kRays + " --out " + exact.string())
                .status,
            0);
        const Json traced = run_json("visits --trace " + trace.string() + " --baseline-trace " +
                                     exact.string() + " --json");
        EXPECT_EQ(traced["lod"], live["lod"]);
        EXPECT_EQ(traced["exact"], live["exact"]);
    }
}

TEST(CoverageCommand, StatsCarryThePassesAndReads) {
    const fs::path dir = test::scratch("coverage_command", "render");
    const std::string render = "render --scene leaves --mode ao --size 32x18 --angle 30 --json";
    const Json coverage =
        run_json(render + " --lod-policy coverage --out " + (dir / "coverage").string());
    EXPECT_GT(coverage["lod"]["proxy_passes"].get<uint64_t>(), 0u);
    EXPECT_GT(coverage["lod"]["coverage_reads"].get<uint64_t>(), 0u);
    EXPECT_EQ(coverage["exact"]["proxy_passes"].get<uint64_t>(), 0u) << "T = 0 draws nothing";
    EXPECT_EQ(coverage["exact"]["coverage_reads"].get<uint64_t>(), 0u);
    uint64_t passes = 0;  // the ray types' counts add up to the total
    for (const auto& [type, entry] : coverage["lod"]["by_ray_type"].items())
        passes += entry["proxy_passes"].get<uint64_t>();
    EXPECT_EQ(passes, coverage["lod"]["proxy_passes"].get<uint64_t>());
    const Json paper = run_json(render + " --out " + (dir / "paper").string());
    EXPECT_EQ(paper["lod"]["proxy_passes"].get<uint64_t>(), 0u);
    EXPECT_EQ(paper["lod"]["coverage_reads"].get<uint64_t>(), 0u);
}

// The band varies the coverage policy's extra LOD-test cycle over 0..2 (isa_model/timing/README.md,
// "Sensitivity"): the exact frame does not change, the LOD frame takes more cycles at 2 than at
// 0; a paper render has no such variant. (The model's wave scheduling moves a small frame's
// cycles by a few tenths of a percent either way, more than one cycle per LOD box test does on
// this scene at 32x18, so the frame is 64x36 and only the two ends are compared.)
TEST(CoverageCommand, TheSensitivityBandVariesThePolicyCycle) {
    const fs::path dir = test::scratch("coverage_command", "band");
    const std::string render =
        "render --scene leaves --mode ao --size 64x36 --angle 30 --sensitivity --json";
    const Json coverage =
        run_json(render + " --lod-policy coverage --out " + (dir / "coverage").string());
    uint64_t low = 0, high = 0, ends = 0;
    for (const auto& variant : coverage["sensitivity"]["variants"]) {
        if (variant["parameter"] != "lod_policy.extra_test_cycles") continue;
        ++ends;
        EXPECT_EQ(variant["cycles_exact"], coverage["exact"]["cycles"]) << "no LOD test: no cost";
        (variant["end"] == "low" ? low : high) = variant["cycles_lod"].get<uint64_t>();
    }
    EXPECT_EQ(ends, 2u);
    EXPECT_GT(low, 0u);
    EXPECT_GT(high, low);
    const Json paper = run_json(render + " --out " + (dir / "paper").string());
    for (const auto& variant : paper["sensitivity"]["variants"])
        EXPECT_NE(variant["parameter"], "lod_policy.extra_test_cycles");
}

// Sweep rows: proxy_passes_lod and coverage_reads_lod are the table's last columns, from the
// run's stats; a row recorded before them (same cell format) reads them as null.
TEST(CoverageCommand, SweepRowsCarryThePassesAndReadsAfterEveryOlderColumn) {
    const fs::path dir = test::scratch("coverage_command", "sweep");
    const std::string sweep =
        "sweep --scenes leaves --modes ao --angles 30 --size 32x18 --policies paper,coverage "
        "--out " +
        (dir / "table").string();
    const test::RunOptions no_flip{.env = "BVHSIM_FLIP_SCRIPT=/nonexistent/flip_mean.py",
                                   .timeout_s = 300};
    const test::CommandRun first = test::run_bvhsim(sweep, no_flip);
    ASSERT_EQ(first.status, 0) << first.err;
    const Json table = Json::parse(test::slurp(dir / "table" / "table.json"));
    // The coverage counts after every older column; after them only the correctly named count
    // columns, appended later (from box_instructions_exact on).
    const auto& columns = table["columns"];
    const auto at = [&](const std::string& name) {
        return std::find(columns.begin(), columns.end(), name) - columns.begin();
    };
    ASSERT_LT(at("box_instructions_exact"), static_cast<std::ptrdiff_t>(columns.size()));
    EXPECT_EQ(at("proxy_passes_lod"), at("box_instructions_exact") - 2);
    EXPECT_EQ(at("coverage_reads_lod"), at("box_instructions_exact") - 1);
    EXPECT_GT(at("proxy_passes_lod"), at("dram_bytes_per_ray_lod"));
    EXPECT_EQ(columns.back(), "relative_node_reads_ao");
    ASSERT_EQ(table["rows"].size(), 2u);
    for (const auto& row : table["rows"]) {
        const bool coverage = row["lod_policy"] == "coverage:miss=pass";
        const Json stats = Json::parse(
            test::slurp(dir / "table" / row["run_dir"].get<std::string>() / "stats.json"));
        EXPECT_EQ(row["proxy_passes_lod"], stats["lod"]["proxy_passes"]);
        EXPECT_EQ(row["coverage_reads_lod"], stats["lod"]["coverage_reads"]);
        EXPECT_EQ(row["proxy_passes_lod"].get<uint64_t>() > 0u, coverage) << row["lod_policy"];
    }
    // Strip the new columns from every cell record, as a sweep before them wrote it, and
    // assemble the table again from the records.
    for (const auto& entry : fs::directory_iterator(dir / "table" / "cells")) {
        const fs::path file = entry.path() / "row.json";
        Json record = Json::parse(test::slurp(file));
        for (const Json& name : columns)
            if (at("proxy_passes_lod") <= at(name)) record["row"].erase(name.get<std::string>());
        std::ofstream(file) << record.dump(2);
    }
    const test::CommandRun again = test::run_bvhsim(sweep + " --assemble", no_flip);
    ASSERT_EQ(again.status, 0) << again.err;
    const Json reread = Json::parse(test::slurp(dir / "table" / "table.json"));
    for (size_t i = 0; i < reread["rows"].size(); ++i) {
        const Json& row = reread["rows"][i];
        EXPECT_TRUE(row["proxy_passes_lod"].is_null());
        EXPECT_TRUE(row["coverage_reads_lod"].is_null());
        // The renamed columns read the columns they replace.
        EXPECT_EQ(row["relative_node_reads"], table["rows"][i]["relative_node_reads"]);
        EXPECT_EQ(row["relative_node_reads"], row["relative_fetches"]);
        EXPECT_EQ(row["node_reads_ao_exact"], row["fetches_ao_exact"]);
        EXPECT_EQ(row["box_instructions_lod"], row["box_fetches_lod"]);
    }
    std::istringstream csv(test::slurp(dir / "table" / "table.csv"));
    std::string header, line;
    std::getline(csv, header);
    std::getline(csv, line);
    std::vector<std::string> cells;
    std::stringstream split(line);
    for (std::string cell; std::getline(split, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), columns.size()) << line;
    EXPECT_EQ(cells[at("proxy_passes_lod")], "") << "a null is an empty csv cell";
    EXPECT_EQ(cells[at("coverage_reads_lod")], "");
    EXPECT_EQ(cells[at("relative_node_reads")], cells[at("relative_fetches")]);
    EXPECT_NE(cells[at("relative_node_reads")], "");
}

}  // namespace
}  // namespace bvhsim::cli
