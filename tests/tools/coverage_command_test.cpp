// The coverage LOD policy end to end (docs/lod_policies.md §6): `visits`, `trace record` and
// `trace replay` carry its coverage table (visits and record build it as render does; replay
// rebuilds it from the node image), so their results are the policy's and a recorded trace
// replays bit for bit, in both node formats.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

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

}  // namespace
}  // namespace bvhsim::cli
