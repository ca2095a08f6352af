// `bvhsim visits` end to end: its totals equal the traversal counters that `bvhsim trace info`
// reports for the same rays, the sections sum to the totals, T = 0 saves and changes nothing,
// a trace gives the report of the live run it was recorded from, and bad traces are refused.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/cli_harness.h"

namespace bvhsim::cli {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

fs::path tmp_dir() {
    return test::scratch("visits_command", "", false);
}

using test::slurp;
using Outcome = test::CommandRun;

Outcome run(const std::string& args) {
    return test::run_bvhsim(args);
}

Json run_json(const std::string& args) {
    const Outcome r = run(args);
    EXPECT_EQ(r.status, 0) << args << ": " << r.err;
    return Json::parse(r.out);
}

const std::string kWorkload = "--scene cornell --size 32x24 --ao-rays 2 --threads 2";

fs::path record(const std::string& name, const std::string& options) {
    const fs::path trace = tmp_dir() / name;
    const Outcome r = run("trace record --embed-image --out " + trace.string() + " " + options);
    EXPECT_EQ(r.status, 0) << r.err;
    return trace;
}

uint64_t sum(const Json& rows, const char* key) {
    uint64_t total = 0;
    for (const auto& row : rows) total += row[key].get<uint64_t>();
    return total;
}

int64_t sum_signed(const Json& rows, const char* key) {
    int64_t total = 0;
    for (const auto& row : rows) total += row[key].get<int64_t>();
    return total;
}

// Every section of one run adds up to its totals.
void expect_sections_sum_to_totals(const Json& r, bool with_savings) {
    const Json& t = r["totals"];
    EXPECT_EQ(sum(r["by_depth"], "box_fetches"), t["box_fetches"].get<uint64_t>());
    EXPECT_EQ(sum(r["by_depth"], "tri_fetches"), t["tri_fetches"].get<uint64_t>());
    EXPECT_EQ(sum(r["by_depth"], "proxies"), t["proxies"].get<uint64_t>());
    EXPECT_EQ(r["accepted"]["count"].get<uint64_t>(), t["proxies"].get<uint64_t>());
    EXPECT_EQ(r["rays"]["count"], t["rays"]);
    for (const char* group : {"by_outcome", "by_ray_type", "by_bounce"}) {
        EXPECT_EQ(sum(r[group], "box_fetches"), t["box_fetches"].get<uint64_t>()) << group;
        EXPECT_EQ(sum(r[group], "tri_fetches"), t["tri_fetches"].get<uint64_t>()) << group;
        if (!with_savings) continue;
        EXPECT_EQ(sum_signed(r[group], "box_fetches_saved"), t["box_fetches_saved"].get<int64_t>())
            << group;
        EXPECT_EQ(sum_signed(r[group], "tri_fetches_saved"), t["tri_fetches_saved"].get<int64_t>())
            << group;
    }
    // Each ray type's depth and outcome profiles add up to all rays' totals.
    uint64_t type_box = 0, type_tri = 0, type_inside = 0, all_inside = 0;
    for (const auto& [type, entry] : r["by_ray_type"].items()) {
        type_box += sum(entry["by_depth"], "box_fetches");
        type_tri += sum(entry["by_outcome"], "tri_fetches");
        type_inside += sum(entry["by_depth"], "origin_inside_fetches");
        EXPECT_EQ(entry["origin_inside_fetches"].get<uint64_t>(),
                  sum(entry["by_depth"], "origin_inside_fetches"));
    }
    all_inside = sum(r["by_depth"], "origin_inside_fetches");
    EXPECT_EQ(type_box, t["box_fetches"].get<uint64_t>());
    EXPECT_EQ(type_tri, t["tri_fetches"].get<uint64_t>());
    EXPECT_EQ(type_inside, all_inside);
    if (with_savings) {
        EXPECT_EQ(sum_signed(r["by_depth"], "box_fetches_saved"),
                  t["box_fetches_saved"].get<int64_t>());
        EXPECT_EQ(sum_signed(r["by_depth"], "tri_fetches_saved"),
                  t["tri_fetches_saved"].get<int64_t>());
    }
}

// The totals of a trace's counters, as `bvhsim trace info` sums them.
void expect_totals_equal_trace_counters(const Json& totals, const fs::path& trace) {
    const Json info = run_json("trace info " + trace.string() + " --json");
    uint64_t box = 0, tri = 0, proxies = 0;
    for (const auto& [type, entry] : info["by_ray_type"].items()) {
        box += entry["box_fetches"].get<uint64_t>();
        tri += entry["tri_fetches"].get<uint64_t>();
        proxies += entry["proxies"].get<uint64_t>();
    }
    EXPECT_EQ(totals["box_fetches"].get<uint64_t>(), box);
    EXPECT_EQ(totals["tri_fetches"].get<uint64_t>(), tri);
    EXPECT_EQ(totals["proxies"].get<uint64_t>(), proxies);
    EXPECT_EQ(totals["rays"], info["rays"]);
}

TEST(VisitsCommand, LiveTotalsEqualTheCountersAndSectionsSumToThem) {
    const Json live = run_json("visits " + kWorkload + " --angle 30 --json");
    ASSERT_TRUE(live["compared"].get<bool>());
    expect_totals_equal_trace_counters(live["lod"]["totals"],
                                       record("ao30.trace", kWorkload + " --angle 30"));
    expect_totals_equal_trace_counters(live["exact"]["totals"], record("ao0.trace", kWorkload));
    expect_sections_sum_to_totals(live["exact"], false);
    expect_sections_sum_to_totals(live["lod"], true);
    EXPECT_GT(live["lod"]["totals"]["proxies"].get<uint64_t>(), 0u);
    EXPECT_GT(live["lod"]["totals"]["box_fetches_saved"].get<int64_t>(), 0);
    // The root is fetched once per ray and always counts as holding the origin.
    EXPECT_EQ(live["lod"]["by_depth"][0]["box_fetches"], live["lod"]["totals"]["rays"]);
    EXPECT_EQ(live["lod"]["by_depth"][0]["origin_inside_fetches"], live["lod"]["totals"]["rays"]);
    const Json& changed = live["lod"]["rays"]["changed_outcome"];
    EXPECT_EQ(changed["count"].get<uint64_t>(),
              changed["miss_to_hit"].get<uint64_t>() + changed["hit_to_miss"].get<uint64_t>());
    EXPECT_EQ(changed["unpaired"].get<uint64_t>(), 0u) << "the workload's rays pair one to one";
}

TEST(VisitsCommand, AtAngleZeroNothingIsSavedOrChanged) {
    const Json r = run_json("visits " + kWorkload + " --angle 0 --json");
    const Json& lod = r["lod"];
    EXPECT_EQ(lod["totals"]["box_fetches_saved"].get<int64_t>(), 0);
    EXPECT_EQ(lod["totals"]["tri_fetches_saved"].get<int64_t>(), 0);
    EXPECT_EQ(lod["totals"]["proxies"].get<uint64_t>(), 0u);
    EXPECT_EQ(lod["rays"]["changed_outcome"]["count"].get<uint64_t>(), 0u);
    for (const auto& row : lod["by_depth"]) {
        EXPECT_EQ(row["box_fetches_saved"].get<int64_t>(), 0);
        EXPECT_EQ(row["tri_fetches_saved"].get<int64_t>(), 0);
    }
    for (const auto& [name, entry] : lod["by_outcome"].items()) {
        EXPECT_EQ(entry["box_fetches_saved"].get<int64_t>(), 0) << name;
        EXPECT_EQ(entry["tri_fetches_saved"].get<int64_t>(), 0) << name;
    }
    EXPECT_EQ(lod["by_outcome"]["miss_to_hit"]["rays"].get<uint64_t>(), 0u);
    EXPECT_EQ(lod["by_outcome"]["hit_to_miss"]["rays"].get<uint64_t>(), 0u);
}

TEST(VisitsCommand, ATraceGivesTheReportOfTheLiveRunItWasRecordedFrom) {
    const fs::path lod = record("same30.trace", kWorkload + " --angle 30");
    const fs::path exact = record("same0.trace", kWorkload);
    const Json live = run_json("visits " + kWorkload + " --angle 30 --json");
    const Json traced =
        run_json("visits --trace " + lod.string() + " --exact-trace " + exact.string() + " --json");
    EXPECT_EQ(traced["exact"], live["exact"]);
    EXPECT_EQ(traced["lod"], live["lod"]);
    EXPECT_EQ(traced["why"], live["why"]);
    EXPECT_EQ(traced["source"]["exact_trace"], exact.string());
    EXPECT_EQ(traced["source"]["baseline_trace"], exact.string()) << "the deprecated key kept";
    // --baseline-trace: the deprecated name of --exact-trace, the same report.
    EXPECT_EQ(run_json("visits --trace " + lod.string() + " --baseline-trace " + exact.string() +
                       " --json"),
              traced);
    // One trace alone gives the run it was recorded as.
    const Json alone = run_json("visits --trace " + lod.string() + " --json");
    EXPECT_FALSE(alone.contains("exact"));
    EXPECT_EQ(alone["lod"]["totals"]["box_fetches"], live["lod"]["totals"]["box_fetches"]);
    EXPECT_EQ(alone["lod"]["by_depth"].size(), live["lod"]["by_depth"].size());
    const Json exact_alone = run_json("visits --trace " + exact.string() + " --json");
    EXPECT_FALSE(exact_alone.contains("lod"));
    EXPECT_EQ(exact_alone["exact"]["totals"], live["exact"]["totals"]);
}

// Each key that calls a count of instructions "fetches" has its correctly named key beside it
// (fetches -> instructions, fetch -> instruction), with the same value, wherever it appears
// (docs/visits.md, Keys).
TEST(VisitsCommand, InstructionCountsHaveTheirNamesBesideTheFetchKeys) {
    const Json report = run_json("visits " + kWorkload + " --angle 30 --json");
    const auto renamed = [](std::string key) {
        const size_t plural = key.find("fetches");
        return plural != std::string::npos ? key.replace(plural, 7, "instructions")
                                           : key.replace(key.find("fetch"), 5, "instruction");
    };
    std::set<std::string> old_keys;
    std::function<void(const Json&)> walk = [&](const Json& node) {
        if (node.is_array())
            for (const Json& item : node) walk(item);
        if (!node.is_object()) return;
        for (const auto& item : node.items()) {
            if (item.key().find("fetch") != std::string::npos) {
                old_keys.insert(item.key());
                ASSERT_TRUE(node.contains(renamed(item.key()))) << item.key();
                EXPECT_EQ(node[renamed(item.key())], item.value()) << item.key();
            }
            walk(item.value());
        }
    };
    walk(report);
    EXPECT_EQ(old_keys, (std::set<std::string>{
                            "box_fetches", "box_fetches_saved", "fetch_histogram", "fetch_share",
                            "fetches", "fetches_per_ray", "miss_fetch_share",
                            "origin_inside_fetches", "tri_fetches", "tri_fetches_saved"}));
    EXPECT_GT(report["lod"]["totals"]["box_instructions_saved"].get<int64_t>(), 0);
    EXPECT_EQ(report["lod"]["hot_nodes"][0]["instructions"],
              report["lod"]["hot_nodes"][0]["fetches"]);
}

TEST(VisitsCommand, TheSameReportOnEveryThreadCountAndBackend) {
    const std::string options = "visits --scene cornell --size 32x24 --angle 30 --json";
    Json one = run_json(options + " --threads 1");
    Json two = run_json(options + " --threads 2");
    EXPECT_EQ(one, two);
    const Outcome opencl = run(options + " --backend opencl");
    if (opencl.status != 0) GTEST_SKIP() << "no OpenCL device: " << opencl.err;
    Json other = Json::parse(opencl.out);
    other.erase("source");
    one.erase("source");
    EXPECT_EQ(one, other) << "cpu and opencl traverse bit for bit alike";
}

TEST(VisitsCommand, APathTracedRunByBounceMatchesItsTrace) {
    const std::string pt = "--scene cornell --size 16x12 --spp 1 --mode pt --threads 2";
    const Json live = run_json("visits " + pt + " --angle 30 --json");
    const fs::path lod = record("pt30.trace", pt + " --angle 30");
    const fs::path exact = record("pt0.trace", pt);
    expect_totals_equal_trace_counters(live["lod"]["totals"], lod);
    expect_totals_equal_trace_counters(live["exact"]["totals"], exact);
    expect_sections_sum_to_totals(live["lod"], true);
    const Json traced = run_json("visits --trace " + lod.string() + " --baseline-trace " +
                                 exact.string() + " --json");
    EXPECT_EQ(traced["exact"], live["exact"]);
    EXPECT_EQ(traced["lod"], live["lod"]);
    // Paths diverge after a proxy hit: later rays are different queries, left unpaired.
    EXPECT_GT(live["lod"]["by_outcome"]["unpaired"]["rays"].get<uint64_t>(), 0u);
    EXPECT_TRUE(live["lod"]["by_bounce"].contains("0"));
    EXPECT_TRUE(live["lod"]["by_bounce"].contains("1"));
    EXPECT_TRUE(live["lod"]["by_ray_type"].contains("shadow"));
}

TEST(VisitsCommand, AWorkloadLooksThroughTheGivenView) {
    const Json corner = run_json("visits " + kWorkload + " --view corner --angle 30 --json");
    const Json front = run_json("visits " + kWorkload + " --view front --angle 30 --json");
    EXPECT_NE(corner["exact"]["totals"], front["exact"]["totals"]) << "other camera rays";
    expect_totals_equal_trace_counters(
        corner["lod"]["totals"],
        record("ao30_corner.trace", kWorkload + " --view corner --angle 30"));
}

TEST(VisitsCommand, ARenderRunLooksThroughTheGivenView) {
    const std::string pt = "--scene cornell --size 16x12 --spp 1 --mode pt --threads 2";
    const Json corner = run_json("visits " + pt + " --view corner --angle 30 --json");
    const Json front = run_json("visits " + pt + " --view front --angle 30 --json");
    EXPECT_NE(corner["exact"]["totals"], front["exact"]["totals"]) << "another image";
    expect_totals_equal_trace_counters(
        corner["lod"]["totals"], record("pt30_corner.trace", pt + " --view corner --angle 30"));
}

TEST(VisitsCommand, OutWritesTheReportTheWhyLineAndThePictures) {
    const fs::path dir = tmp_dir() / "out";
    fs::remove_all(dir);
    const Outcome r = run("visits " + kWorkload + " --angle 30 --out " + dir.string());
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* name :
         {"visits.json", "why.json", "index.html", "depth.png", "fetches.png", "ratio.png"})
        EXPECT_TRUE(fs::exists(dir / name)) << name;
    for (const auto& entry : fs::directory_iterator(dir))
        EXPECT_NE(entry.path().extension(), ".partial") << entry.path();
    const Json visits = Json::parse(slurp(dir / "visits.json"));
    const Json why = Json::parse(slurp(dir / "why.json"));
    EXPECT_EQ(why["why"], visits["why"]);
    EXPECT_EQ(why["reasons"].size(), 3u);
    EXPECT_NE(slurp(dir / "index.html").find(why["why"].get<std::string>().substr(0, 20)),
              std::string::npos);
}

TEST(VisitsCommand, BadTracesAndOptionsAreRefusedWithOneLine) {
    const fs::path good = record("bad_source.trace", kWorkload + " --angle 30");
    const std::string bytes = slurp(good);
    const fs::path truncated = tmp_dir() / "truncated.trace";
    std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() * 2 / 3);
    const fs::path flipped = tmp_dir() / "flipped.trace";
    std::string changed = bytes;
    changed[changed.size() / 2] = static_cast<char>(changed[changed.size() / 2] ^ 0x10);
    std::ofstream(flipped, std::ios::binary) << changed;
    const fs::path no_image = tmp_dir() / "no_image.trace";
    ASSERT_EQ(run("trace record --out " + no_image.string() + " " + kWorkload).status, 0);
    for (const std::string& args : std::vector<std::string>{
             "visits --trace " + truncated.string(), "visits --trace " + flipped.string(),
             "visits --trace " + no_image.string(), "visits --trace /nonexistent.trace",
             "visits --trace " + std::string(BVHSIM_SOURCE_DIR) +
                 "/tests/data/bad_input/bad_magic.trace",
             "visits --trace " + std::string(BVHSIM_SOURCE_DIR) +
                 "/tests/data/bad_input/truncated_header.trace",
             "visits --baseline-trace " + good.string(), "visits --exact-trace " + good.string(),
             "visits --trace " + good.string() + " --exact-trace " + good.string() +
                 " --baseline-trace " + good.string(),
             "visits --hot-nodes -1", "visits --trace " + good.string() + " --mode pt"}) {
        const Outcome r = run(args);
        EXPECT_EQ(r.status, 2) << args;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
        EXPECT_TRUE(r.out.empty()) << args;
    }
}

}  // namespace
}  // namespace bvhsim::cli
