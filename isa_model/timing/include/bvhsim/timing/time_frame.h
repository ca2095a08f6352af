// time_frame.h: a frame of dispatches timed on one machine (simulate.h's FrameSimulator), the
// way every command times a render's, a workload's or a trace's frame.
#pragma once

#include <vector>

#include "bvhsim/timing/instruction_streams.h"
#include "bvhsim/timing/timing_config.h"
#include "bvhsim/timing/timing_report.h"

namespace bvhsim::timing {

/// The whole frame on one machine, gpu.scale "auto" sized by its first dispatch's rays; each
/// dispatch's streams are validated first (std::invalid_argument).
TimingReport time_frame(const std::vector<InstructionStreams>& frame, const TimingConfig& config);

}  // namespace bvhsim::timing
