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
    workload.height = 240;  // 76800 camera rays: two pieces
    ASSERT_GT(workload.width * workload.height, static_cast<int>(kPieceRays));
    workload.ao_rays = 2;
    workload.angle_degrees = 30.0f;
    const timing::TimingConfig config;
    for (const char* rays : {"ao", "camera"}) {
        SCOPED_TRACE(rays);
        workload.rays = rays;
        const WorkloadTiming timed = time_workload(workload, prepared, config);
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
        EXPECT_FALSE(time_workload(exact, prepared, config).baseline.has_value());
    }
}

}  // namespace
}  // namespace bvhsim::traversal
