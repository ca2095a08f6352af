// `bvhsim timing` on a workload without storing its streams: the camera rays are traced and
// timed once, piece by piece, and the machine after the camera dispatch is copied for the AO
// dispatch of the exact and of the LOD rays, which are traced and timed side by side on their
// own threads. The reports are the bits the stored-streams frames give
// (isa_model/timing/README.md, "Frames and dispatches").
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "bvhsim/timing/instruction_streams.h"
#include "bvhsim/timing/timing_config.h"
#include "bvhsim/timing/timing_report.h"
#include "bvhsim/traversal/density_tiles.h"
#include "bvhsim/traversal/ray_workload.h"

namespace bvhsim::traversal {

struct WorkloadTiming {
    /// The workload's last dispatch: its AO rays (--rays ao) or its camera rays, at its angle.
    timing::TimingReport measured;
    /// The same dispatch with the exact instruction (angle 0), when the workload's angle > 0.
    std::optional<timing::TimingReport> baseline;
    double model_seconds = 0.0;            ///< CPU time in the model, summed over its threads
    uint64_t model_lane_instructions = 0;  ///< lane instructions the model replayed
    /// Wall time of the camera dispatch, traced and timed (--rays camera: of its dispatches at
    /// every angle, side by side), and of the AO dispatches side by side (0 without AO rays).
    double camera_seconds = 0.0;
    double ao_seconds = 0.0;
};

/// The workload's frame with its streams stored: one dispatch per traced batch, in order (what
/// `timing --sensitivity` times, and the reference the piecewise path must reproduce).
std::vector<timing::InstructionStreams> workload_streams(const Workload& workload,
                                                         const bvh::PreparedScene& prepared);

/// Times the workload's frame (its camera dispatch, then with --rays ao its AO dispatch). With
/// TimingDensity::kFrame the timed pixels are density_plan()'s bands of the workload's frame
/// at 1080p density (their warm-up rows warm the caches) on a GPU of the bands' share of the
/// frame under gpu.scale "auto"; with kRun, the workload's own pixels on a GPU sized by the
/// camera rays (isa_model/timing/README.md, "Ray density").
WorkloadTiming time_workload(const Workload& workload, const bvh::PreparedScene& prepared,
                             const timing::TimingConfig& config,
                             TimingDensity density = TimingDensity::kFrame);

/// time_workload on a given plan (a tile frame of another reference size, for tests): its
/// frame's pixels at one AO ray per hit when the plan is not the workload's own frame.
WorkloadTiming time_workload_on_plan(const Workload& workload, const bvh::PreparedScene& prepared,
                                     const timing::TimingConfig& config, const DensityPlan& plan);

/// As above, and empties `prepared.scene` as the frame stops reading it: its normals, uvs,
/// materials and textures at once (no dispatch reads them), its geometry once the camera
/// dispatch has given the AO rays their surface points (at once with --rays camera): the AO
/// dispatches read only the node image, and the scene is the largest thing after it (the
/// courtyard: about 145 MB of a 1080p frame's peak). The report is the same;
/// `prepared.build`, `size`, `view` and the scene's camera until it is emptied are kept.
WorkloadTiming time_workload_releasing_scene(const Workload& workload, bvh::PreparedScene& prepared,
                                             const timing::TimingConfig& config,
                                             TimingDensity density = TimingDensity::kFrame);

}  // namespace bvhsim::traversal
