// `bvhsim trace record | info | replay`, `bvhsim timing` and `bvhsim traverse` end to end: a
// path-traced render's batches (every ray type and bounce) are recorded, described, replayed and
// timed.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tools/cli_harness.h"

namespace bvhsim::cli {
namespace {

namespace fs = std::filesystem;

// The traces' folder, test_tmp/trace_command (kept between runs: each test writes its own names).
const fs::path kTraces = test::scratch("trace_command", "", false);

std::string run_json(const std::string& args, int expected_status = 0) {
    const test::CommandRun run = test::run_bvhsim(args);
    EXPECT_EQ(run.status, expected_status) << args;
    return run.out;
}

TEST(TraceCommand, RecordsARenderReplaysAndTimesIt) {
    const fs::path trace = kTraces / "pt.trace";
    run_json("trace record --out " + trace.string() +
             " --scene cornell --mode pt --angle 30 --size 16x12 --spp 2");
    ASSERT_TRUE(fs::exists(trace));
    const auto info = nlohmann::json::parse(run_json("trace info " + trace.string() + " --json"));
    EXPECT_TRUE(info["by_ray_type"].contains("camera"));
    EXPECT_TRUE(info["by_ray_type"].contains("shadow"));
    EXPECT_TRUE(info["by_ray_type"].contains("bounce/bounce 1"));
    EXPECT_GT(info["instructions"].get<uint64_t>(), info["rays"].get<uint64_t>());
    const auto replay =
        nlohmann::json::parse(run_json("trace replay " + trace.string() + " --timing --json"));
    EXPECT_TRUE(replay["ok"].get<bool>());
    EXPECT_EQ(replay["instructions"], info["instructions"]);
    EXPECT_GT(replay["timing"]["cycles"]["total"].get<uint64_t>(), 0u);
    EXPECT_EQ(replay["timing"]["instructions"]["lane"], info["instructions"]);
    const auto timing =
        nlohmann::json::parse(run_json("timing --trace " + trace.string() + " --json"));
    EXPECT_EQ(timing["cycles"], replay["timing"]["cycles"]) << "the same streams, the same model";
}

TEST(TraceCommand, TheViewGoesIntoTheTraceSettings) {
    const fs::path& dir = kTraces;
    for (const char* mode : {"", " --mode ao"}) {
        SCOPED_TRACE(mode);
        const fs::path trace = dir / "view.trace";
        run_json("trace record --out " + trace.string() + " --scene cornell --view corner" +
                 " --size 16x12" + mode);
        const auto info =
            nlohmann::json::parse(run_json("trace info " + trace.string() + " --json"));
        const auto& view = info["settings"]["view"];
        EXPECT_EQ(view["name"], "corner");
        EXPECT_EQ(view["fov_degrees"], 60.0);
        EXPECT_EQ(view["eye"].size(), 3u);
    }
    const fs::path trace = dir / "camera.trace";
    run_json("trace record --out " + trace.string() +
             " --scene cornell --camera 0,1,3,0,1,0,33 --size 16x12");
    const auto info = nlohmann::json::parse(run_json("trace info " + trace.string() + " --json"));
    EXPECT_EQ(info["settings"]["view"]["name"], "camera");
    EXPECT_EQ(info["settings"]["view"]["fov_degrees"], 33.0);
    run_json("trace record --out " + (dir / "bad.trace").string() +
                 " --scene cornell --view nope --size 16x12",
             2);
    EXPECT_FALSE(fs::exists(dir / "bad.trace"));
}

TEST(TraceCommand, TimingComparesExactAndLod) {
    const auto t =
        nlohmann::json::parse(run_json("timing --scene cornell --size 32x24 --angle 30 --json"));
    ASSERT_TRUE(t.contains("baseline"));
    ASSERT_TRUE(t.contains("relative"));
    EXPECT_TRUE(t["lod"].get<bool>());
    EXPECT_FALSE(t["baseline"]["lod"].get<bool>());
    EXPECT_LE(t["instructions"]["lane"].get<uint64_t>(),
              t["baseline"]["instructions"]["lane"].get<uint64_t>());
    run_json("timing --scene cornell --timing-config /nonexistent.json", 2);
}

// --exact-trace, and --baseline-trace as its deprecated name: the same comparison; both at once
// are refused.
TEST(TraceCommand, TimingTakesTheExactTraceUnderEitherName) {
    const std::string workload = " --scene cornell --size 16x12 --ao-rays 1";
    const fs::path lod = kTraces / "alias30.trace", exact = kTraces / "alias0.trace";
    run_json("trace record --out " + lod.string() + workload + " --angle 30");
    run_json("trace record --out " + exact.string() + workload);
    const std::string timing = "timing --json --trace " + lod.string();
    const auto now = nlohmann::json::parse(run_json(timing + " --exact-trace " + exact.string()));
    const auto old =
        nlohmann::json::parse(run_json(timing + " --baseline-trace " + exact.string()));
    EXPECT_EQ(now["exact"], old["exact"]);
    EXPECT_EQ(now["exact"], now["baseline"]);
    EXPECT_EQ(now["relative"], old["relative"]);
    EXPECT_FALSE(now["exact"]["lod"].get<bool>());
    const test::CommandRun both = test::run_bvhsim(timing + " --exact-trace " + exact.string() +
                                                   " --baseline-trace " + exact.string());
    EXPECT_EQ(both.status, 2);
    EXPECT_NE(both.err.find("same option"), std::string::npos) << both.err;
    EXPECT_EQ(test::run_bvhsim("timing --exact-trace " + exact.string()).status, 2);
}

// bvhsim traverse names its instruction counts beside the *_fetches keys, the same values.
TEST(TraverseCommand, InstructionCountsBesideTheFetchKeys) {
    const auto out = nlohmann::json::parse(
        run_json("traverse --scene cornell --size 16x12 --angles 0,30 --threads 2 --json"));
    ASSERT_EQ(out["results"].size(), 2u);
    for (const auto& row : out["results"]) {
        EXPECT_EQ(row["box_instructions"], row["box_fetches"]);
        EXPECT_EQ(row["tri_instructions"], row["tri_fetches"]);
        EXPECT_EQ(row["box_instructions_per_ray"], row["box_fetches_per_ray"]);
        EXPECT_EQ(row["tri_instructions_per_ray"], row["tri_fetches_per_ray"]);
        EXPECT_GT(row["box_instructions"].get<uint64_t>(), row["rays"].get<uint64_t>());
    }
}

}  // namespace
}  // namespace bvhsim::cli
