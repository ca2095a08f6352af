// frame_comparison.h: an exact and a LOD frame timed on the same machine, as `bvhsim timing`
// reports them: the measured dispatch of each (a workload's last batch, or a trace's whole
// frame), their relative cost, and the sensitivity band of the relative cycles
// (isa_model/timing/README.md, "Frames and dispatches").
#pragma once

#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "bvhsim/timing/instruction_streams.h"
#include "bvhsim/timing/timing_config.h"
#include "bvhsim/timing/timing_report.h"

namespace bvhsim::timing {

/// The model's own cost: wall seconds in the simulator and the lane instructions it replayed
/// (its speed, apart from building the scene and tracing; not reproducible).
struct ModelCost {
    double seconds = 0.0;
    uint64_t lane_instructions = 0;
    void add(double more_seconds, uint64_t more_lane_instructions) {
        seconds += more_seconds;
        lane_instructions += more_lane_instructions;
    }
};

/// How a frame is measured.
struct MeasuredPart {
    uint64_t reference_rays = 0;  ///< gpu.scale "auto" is sized by these rays per pass
    bool whole_frame = false;     ///< every dispatch (a trace); else the last one (a workload)
    int repeats = 1;  ///< 2: the frame runs twice and the second, warm-cache run is measured
};

/// The measured part of `frame` after the dispatches before it on the same machine; every
/// dispatch's streams are validated first (std::invalid_argument).
TimingReport time_measured(const std::vector<InstructionStreams>& frame, const TimingConfig& config,
                           const MeasuredPart& part, ModelCost& cost);

/// `lod`'s report (TimingReport::to_json) with, when `baseline` (the exact frame) is given, its
/// report under "exact" and "baseline" (deprecated) and their ratios under "relative"
/// (compare_reports).
nlohmann::json comparison_json(const TimingReport& lod, const TimingReport* baseline);

/// The LOD frame's report (TimingReport::to_json) with, when `baseline` is given, the exact
/// frame's under "exact" and "baseline" and their ratios under "relative" (compare_reports).
/// gpu.scale "auto" is sized by the baseline's first dispatch, else the frame's.
nlohmann::json compare_frames(const std::vector<InstructionStreams>& frame,
                              const std::vector<InstructionStreams>* baseline,
                              const TimingConfig& config, bool whole_frame, ModelCost& cost);

/// The sensitivity band (sensitivity_json): both frames re-timed with each assumed parameter
/// at the ends of its range, and with steady-state caches (a repeated frame). `nominal` is
/// compare_frames()'s output for the same frames, whose cycles are the band's centre.
nlohmann::json frame_sensitivity(const std::vector<InstructionStreams>& frame,
                                 const std::vector<InstructionStreams>& baseline,
                                 const TimingConfig& config, bool whole_frame,
                                 const nlohmann::json& nominal, ModelCost& cost);

}  // namespace bvhsim::timing
