// `bvhsim timing --json` end to end: a workload's report carries the wall time of its phases,
// which nest (the BVH build inside the scene's preparation, every phase inside the command); a
// camera-ray workload has no AO phase.
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "tools/cli_harness.h"

namespace {

using bvhsim::test::run_bvhsim;

nlohmann::json timing_json(const std::string& args) {
    const bvhsim::test::CommandRun r =
        run_bvhsim("timing --scene cornell --size 16x9 --json " + args);
    EXPECT_EQ(r.status, 0) << r.err;
    return nlohmann::json::parse(r.out);
}

TEST(TimingCommand, AoWorkloadReportsNestedPhaseTimes) {
    const nlohmann::json phases = timing_json("--angle 30")["phases"];
    for (const char* key : {"prepare_seconds", "bvh_build_seconds", "camera_seconds", "ao_seconds",
                            "total_seconds"}) {
        ASSERT_TRUE(phases.contains(key)) << key;
        EXPECT_GT(phases[key].get<double>(), 0.0) << key;
    }
    EXPECT_LE(phases["bvh_build_seconds"].get<double>(), phases["prepare_seconds"].get<double>());
    EXPECT_LE(phases["prepare_seconds"].get<double>() + phases["camera_seconds"].get<double>() +
                  phases["ao_seconds"].get<double>(),
              phases["total_seconds"].get<double>());
}

TEST(TimingCommand, CameraWorkloadHasNoAoPhase) {
    const nlohmann::json phases = timing_json("--rays camera --angle 30")["phases"];
    EXPECT_GT(phases.at("camera_seconds").get<double>(), 0.0);
    EXPECT_FALSE(phases.contains("ao_seconds"));
}

}  // namespace
