// --lod-policy and --policies end to end (docs/lod_policies.md): bad names exit 2 with one line,
// stats.json and traces name the policy in its canonical spelling, a trace recorded under a
// policy replays bit for bit (its rays carry the policy), and old traces read as paper.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "tools/cli_harness.h"

namespace bvhsim::cli {
namespace {

namespace fs = std::filesystem;

void expect_usage_error(const std::string& args, const std::string& words) {
    const test::CommandRun run = test::run_bvhsim(args, {.timeout_s = 120});
    EXPECT_EQ(run.status, 2) << args;
    EXPECT_NE(run.err.find(words), std::string::npos) << args << ": " << run.err;
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "one line: " << run.err;
}

TEST(LodPolicyCommand, BadPoliciesAreRefusedWithOneLine) {
    const fs::path out = test::scratch("lod_policy_command", "bad");
    expect_usage_error(
        "render --scene cornell --size 8x6 --lod-policy bogus --out " + (out / "r").string(),
        "--lod-policy: unknown LOD policy 'bogus'");
    expect_usage_error("timing --scene cornell --size 8x6 --angle 30 --lod-policy dither:spread=3",
                       "spread must lie in [0, 1]");
    expect_usage_error(
        "sweep --scenes cornell --modes ao --policies paper,paper --out " + (out / "s").string(),
        "--policies: LOD policy 'paper' given twice");
    expect_usage_error(
        "sweep --scenes cornell --modes ao --policies paper --lod-policy dither "
        "--out " +
            (out / "s").string(),
        "give --policies or --lod-policy, not both");
}

TEST(LodPolicyCommand, StatsAndTracesNameThePolicyAndReplayIt) {
    const fs::path dir = test::scratch("lod_policy_command", "trace");
    const test::CommandRun render = test::run_bvhsim(
        "render --scene cornell --size 16x12 --spp 1 --angle 30 --lod-policy distance:at=exit "
        "--json --out " +
        (dir / "render").string());
    ASSERT_EQ(render.status, 0) << render.err;
    EXPECT_EQ(nlohmann::json::parse(render.out)["settings"]["lod_policy"], "distance:at=exit");

    const fs::path trace = dir / "dither.trace";
    ASSERT_EQ(test::run_bvhsim("trace record --scene cornell --rays ao --size 24x16 --angle 30 "
                               "--lod-policy dither:spread=0.5 --out " +
                               trace.string())
                  .status,
              0);
    const test::CommandRun info = test::run_bvhsim("trace info " + trace.string() + " --json");
    ASSERT_EQ(info.status, 0) << info.err;
    EXPECT_EQ(nlohmann::json::parse(info.out)["settings"]["workload"]["lod_policy"],
              "dither:spread=0.5");
    const test::CommandRun replay = test::run_bvhsim("trace replay " + trace.string());
    EXPECT_EQ(replay.status, 0) << replay.out << replay.err;
}

// Only the coverage policy reads the coverage table, so `bvhsim bvh` builds it on request only.
TEST(LodPolicyCommand, BvhBuildsTheCoverageTableOnlyWhenAsked) {
    const test::CommandRun plain = test::run_bvhsim("bvh --scene leaves --no-embree --json");
    ASSERT_EQ(plain.status, 0) << plain.err;
    EXPECT_TRUE(nlohmann::json::parse(plain.out)["coverage_table"].is_null());
    const test::CommandRun built =
        test::run_bvhsim("bvh --scene leaves --no-embree --coverage-table --json");
    ASSERT_EQ(built.status, 0) << built.err;
    const auto json = nlohmann::json::parse(built.out);
    // Two 4 B words per 64 B node slot: 1/8 of the node bytes.
    EXPECT_EQ(json["coverage_table"]["bytes"].get<uint64_t>(),
              json["node_bytes"].get<uint64_t>() / 8);
    EXPECT_EQ(json["fingerprint"], nlohmann::json::parse(plain.out)["fingerprint"]);
}

TEST(LodPolicyCommand, GoldenTracesWrittenBeforePoliciesReplayAsPaper) {
    const fs::path golden = fs::path(BVHSIM_SOURCE_DIR) / "traces/golden/cornell_ao_t30.trace";
    const test::CommandRun replay = test::run_bvhsim("trace replay " + golden.string());
    EXPECT_EQ(replay.status, 0) << replay.out << replay.err;
    const test::CommandRun info = test::run_bvhsim("trace info " + golden.string() + " --json");
    ASSERT_EQ(info.status, 0);
    EXPECT_FALSE(nlohmann::json::parse(info.out)["settings"]["workload"].contains("lod_policy"))
        << "an old trace has no policy key: readers take it as paper";
}

}  // namespace
}  // namespace bvhsim::cli
