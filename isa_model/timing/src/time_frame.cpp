#include "bvhsim/timing/time_frame.h"

#include "bvhsim/timing/simulate.h"

namespace bvhsim::timing {

TimingReport time_frame(const std::vector<InstructionStreams>& frame, const TimingConfig& config) {
    FrameSimulator simulator(config, ray_count(frame.front()));
    for (const auto& streams : frame) {
        validate_streams(streams);
        simulator.begin_dispatch(streams.lod, streams.base_address);
        simulator.append(streams);
        simulator.end_dispatch();
    }
    return simulator.frame();
}

}  // namespace bvhsim::timing
