// FrameSimulator and the one-call entry points of simulate.h over the simulator (simulator.h).
#include <algorithm>
#include <memory>
#include <stdexcept>
#include <utility>

#include "simulator.h"

namespace bvhsim::timing {

FrameSimulator::FrameSimulator(const TimingConfig& config, uint64_t reference_rays,
                               std::vector<WaveInstructionRecord>* records)
    : m_simulator(std::make_unique<Simulator>(config, reference_rays, records)) {}

FrameSimulator::FrameSimulator(std::unique_ptr<Simulator> simulator)
    : m_simulator(std::move(simulator)) {}

FrameSimulator::~FrameSimulator() = default;
FrameSimulator::FrameSimulator(FrameSimulator&&) noexcept = default;
FrameSimulator& FrameSimulator::operator=(FrameSimulator&&) noexcept = default;

FrameSimulator FrameSimulator::copy() const {
    if (m_simulator->open()) throw std::logic_error("timing model: copy with a dispatch open");
    auto twin = std::make_unique<Simulator>(*m_simulator);
    twin->stop_recording();
    return FrameSimulator(std::move(twin));
}

void FrameSimulator::begin_dispatch(bool lod, uint64_t base_address) {
    m_simulator->begin_dispatch(lod, base_address);
}

void FrameSimulator::append(const InstructionStreams& streams) {
    validate_streams(streams);
    m_simulator->append(streams.offsets, streams.node_pointers);
}

void FrameSimulator::append(std::span<const uint64_t> offsets, std::span<const uint32_t> pointers) {
    m_simulator->append(offsets, pointers);
}

void FrameSimulator::warm(std::shared_ptr<const WarmLines> lines) {
    m_simulator->warm(std::move(lines));
}

void FrameSimulator::warm(std::span<const uint64_t> offsets, std::span<const uint32_t> pointers) {
    m_simulator->warm(std::make_shared<const WarmLines>(
        warm_lines(offsets, pointers, m_simulator->base_address())));
}

TimingReport FrameSimulator::end_dispatch() {
    return m_simulator->end_dispatch();
}

TimingReport FrameSimulator::frame() const {
    return m_simulator->frame();
}

const ScaledGpu& FrameSimulator::gpu() const {
    return m_simulator->gpu();
}

FrameReport simulate_frame(std::span<const InstructionStreams> dispatches,
                           const TimingConfig& config) {
    uint64_t reference = 0;
    for (const auto& streams : dispatches) reference = std::max(reference, ray_count(streams));
    FrameSimulator frame(config, reference);
    FrameReport out;
    for (const auto& streams : dispatches) {
        validate_streams(streams);
        frame.begin_dispatch(streams.lod, streams.base_address);
        frame.append(streams);
        out.dispatches.push_back(frame.end_dispatch());
    }
    out.frame = frame.frame();
    return out;
}

TimingReport simulate(const InstructionStreams& streams, const TimingConfig& config,
                      std::vector<WaveInstructionRecord>* records) {
    validate_streams(streams);
    config.validate();
    FrameSimulator frame(config, ray_count(streams), records);
    frame.begin_dispatch(streams.lod, streams.base_address);
    frame.append(streams);
    return frame.end_dispatch();
}

}  // namespace bvhsim::timing
