// `bvhsim timing` on a workload without storing its streams: the camera rays are traced and
// timed once, piece by piece, and the machine after the camera dispatch is copied for the AO
// dispatch of the exact and of the LOD rays, which are traced and timed side by side on their
// own threads. The reports are the bits the stored-streams frames give
// (isa_model/timing/README.md, "Frames and dispatches").
#pragma once

#include <cstdint>
#include <optional>

#include "bvhsim/ray_workloads.h"
#include "bvhsim/timing/timing_config.h"
#include "bvhsim/timing/timing_report.h"

namespace bvhsim::cli {

struct WorkloadTiming {
    /// The workload's last dispatch: its AO rays (--rays ao) or its camera rays, at its angle.
    timing::TimingReport measured;
    /// The same dispatch with the exact instruction (angle 0), when the workload's angle > 0.
    std::optional<timing::TimingReport> baseline;
    double model_seconds = 0.0;            ///< CPU time in the model, summed over its threads
    uint64_t model_lane_instructions = 0;  ///< lane instructions the model replayed
};

/// Times the workload's frame (its camera dispatch, then with --rays ao its AO dispatch) on one
/// machine whose gpu.scale "auto" is sized by the camera rays.
WorkloadTiming time_workload(const Workload& workload, const PreparedScene& prepared,
                             const timing::TimingConfig& config);

}  // namespace bvhsim::cli
