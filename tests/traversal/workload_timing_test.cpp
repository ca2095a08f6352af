// bvhsim timing on a workload, traced and timed piece by piece (time_workload), gives the bits
// of the frames timed from stored streams (the camera dispatch, then the AO dispatch).
#include <gtest/gtest.h>

#include "bvhsim/timing/simulate.h"
#include "bvhsim/traversal/piecewise_trace.h"
#include "bvhsim/traversal/workload_timing.h"

namespace bvhsim::traversal {
namespace {

// The frame of stored streams (what `timing --sensitivity` times) and its last dispatch.
timing::TimingReport stored_frame_report(const Workload& workload,
                                         const bvh::PreparedScene& prepared,
                                         const timing::TimingConfig& config) {
    const std::vector<timing::InstructionStreams> frame = workload_streams(workload, prepared);
    timing::FrameSimulator simulator(config, timing::ray_count(frame.front()));
    timing::TimingReport last;
    for (const auto& streams : frame) {
        simulator.begin_dispatch(streams.lod, streams.base_address);
        simulator.append(streams);
        last = simulator.end_dispatch();
    }
    return last;
}

TEST(WorkloadTiming, PiecewiseTimingGivesTheStoredFramesBits) {
    const bvh::PreparedScene prepared = bvh::prepare_scene("torus", {}, 4.0f / 3.0f);
    Workload workload;
    workload.scene = "torus";
    workload.width = 320;
    workload.height = 240;  // 76800 camera rays: three pieces
    ASSERT_GT(workload.width * workload.height, static_cast<int>(kPieceRays));
    workload.ao_rays = 2;
    workload.angle_degrees = 30.0f;
    const timing::TimingConfig config;
    for (const char* rays : {"ao", "camera"}) {
        SCOPED_TRACE(rays);
        workload.rays = rays;
        const WorkloadTiming timed = time_workload(workload, prepared, config, TimingDensity::kRun);
        EXPECT_EQ(timed.measured.to_json().dump(),
                  stored_frame_report(workload, prepared, config).to_json().dump());
        ASSERT_TRUE(timed.baseline.has_value());
        Workload exact = workload;
        exact.angle_degrees = 0.0f;
        EXPECT_EQ(timed.baseline->to_json().dump(),
                  stored_frame_report(exact, prepared, config).to_json().dump());
        EXPECT_TRUE(timed.measured.lod);
        EXPECT_FALSE(timed.baseline->lod);
        EXPECT_GT(timed.model_lane_instructions, timed.measured.lane_instructions);
        EXPECT_FALSE(
            time_workload(exact, prepared, config, TimingDensity::kRun).baseline.has_value());
    }
}

// bvhsim timing's way: the scene goes once the camera dispatch is traced, the report stays.
TEST(WorkloadTiming, ReleasingTheSceneAfterTheCameraDispatchKeepsTheReport) {
    bvh::PreparedScene prepared = bvh::prepare_scene("torus", {}, 4.0f / 3.0f);
    Workload workload;
    workload.scene = "torus";
    workload.width = 320;
    workload.height = 240;
    workload.angle_degrees = 30.0f;
    const timing::TimingConfig config;
    const WorkloadTiming kept = time_workload(workload, prepared, config);
    const size_t image_words = prepared.build.image.words.size();
    ASSERT_FALSE(prepared.scene.positions.empty());
    const WorkloadTiming released = time_workload_releasing_scene(workload, prepared, config);
    EXPECT_TRUE(prepared.scene.positions.empty());
    EXPECT_TRUE(prepared.scene.triangles.empty());
    EXPECT_EQ(prepared.build.image.words.size(), image_words);
    EXPECT_EQ(released.measured.to_json().dump(), kept.measured.to_json().dump());
    ASSERT_TRUE(released.baseline.has_value());
    EXPECT_EQ(released.baseline->to_json().dump(), kept.baseline->to_json().dump());
}

}  // namespace
}  // namespace bvhsim::traversal
