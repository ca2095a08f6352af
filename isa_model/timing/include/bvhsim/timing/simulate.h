// The timing model's entry point (isa_model/timing/README.md; the model in a page:
// isa_model/timing/README.md). It replays the instruction streams of waves of 32 rays and never
// computes an instruction's result.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "bvhsim/timing/cache_hierarchy.h"
#include "bvhsim/timing/instruction_streams.h"
#include "bvhsim/timing/timing_config.h"
#include "bvhsim/timing/timing_report.h"

namespace bvhsim::timing {

/// The timeline of one wave instruction (for tests, debugging and plots). Cycles are absolute:
/// alu_ready <= alu_start, alu_start + alu cycles = issue <= lookup_start <= data_ready <=
/// ra_start < done.
struct WaveInstructionRecord {
    uint64_t wave = 0;
    uint64_t cu = 0;
    uint64_t iteration = 0;  ///< index of this instruction in the wave's loop
    uint64_t active_lanes = 0;
    uint64_t unique_lines = 0;
    uint64_t alu_ready = 0;                         ///< wave ready for the loop's ALU work
    uint64_t alu_start = 0;                         ///< its SIMD starts the ALU work
    uint64_t issue = 0;                             ///< the instruction issues
    uint64_t lookup_start = 0;                      ///< first L0 tag lookup
    uint64_t data_ready = 0;                        ///< all node data back at the CU
    uint64_t ra_start = 0;                          ///< first ray accelerator operation
    uint64_t done = 0;                              ///< last result back: the wave may go on
    MemoryLevel critical_level = MemoryLevel::kL0;  ///< level of the line that arrived last

    bool operator==(const WaveInstructionRecord&) const = default;
};

/// The lines a run of untimed rays leaves in the shared caches (functional warming: README
/// "Ray density"). Made once from the rays' streams and given to every model of the frame (the
/// nominal one and each sensitivity variant), so that the warm-up costs each model only the
/// lookups of its distinct lines.
struct WarmLines {
    uint64_t base_address = 0;    ///< the frame's (simulate.h: begin_dispatch)
    std::vector<uint32_t> lines;  ///< counted from the line of base_address; each once
};

/// The distinct lines of the rays' streams (offsets: rays + 1 entries from any start), each
/// at its last use, in the order of those last uses (rays in order, each ray's nodes in stream
/// order, a node's lines in address order). An LRU cache fed these lines ends in the state the
/// whole sequence would leave (only each line's last use sets its age), and the lines of a run
/// split anywhere and joined by concatenate() are the run's. Throws std::invalid_argument for
/// malformed streams.
WarmLines warm_lines(std::span<const uint64_t> offsets, std::span<const uint32_t> pointers,
                     uint64_t base_address = 0);
/// The warm lines of two runs of rays, `second` right after `first` (same base_address): the
/// warm_lines of their streams together, so that a run traced in pieces warms as one.
WarmLines concatenate(const WarmLines& first, const WarmLines& second);

class Simulator;

/// A frame: dispatches timed one after another (each starts when the previous one's last wave
/// ends, as a wavefront renderer's passes depend on each other's results) on one machine whose
/// caches stay warm across the frame (TimingConfig::warm_across_dispatches). Streams may be
/// appended to the open dispatch in pieces (a render's sample passes): with the dynamic
/// distribution the waves already appended are simulated at once, so memory holds about one
/// piece; the other distributions simulate at end_dispatch(). The result is the same bits
/// however the streams are split.
class FrameSimulator {
  public:
    /// `reference_rays` resolves gpu.scale "auto" (scale_gpu). When `records` is given, one
    /// record per wave instruction is appended, in the order the results come back.
    FrameSimulator(const TimingConfig& config, uint64_t reference_rays,
                   std::vector<WaveInstructionRecord>* records = nullptr);
    ~FrameSimulator();
    FrameSimulator(const FrameSimulator&) = delete;
    FrameSimulator& operator=(const FrameSimulator&) = delete;
    FrameSimulator(FrameSimulator&&) noexcept;
    FrameSimulator& operator=(FrameSimulator&&) noexcept;

    /// A second machine in exactly this one's state between dispatches (caches with their
    /// fills in flight, clocks, the frame so far): two continuations of one frame prefix (the
    /// exact and the LOD rays after the same camera pass) give the same bits as two frames
    /// simulated from the start. The copy appends no WaveInstructionRecords. Throws
    /// std::logic_error while a dispatch is open.
    FrameSimulator copy() const;

    /// Opens the next dispatch. Every dispatch of a frame must use the same base_address.
    void begin_dispatch(bool lod, uint64_t base_address = 0);
    /// Appends rays to the open dispatch (validate_streams rules; base_address and lod are the
    /// dispatch's).
    void append(const InstructionStreams& streams);
    /// Appends rays given as stream offsets (rays + 1 entries, from any start) and pointers.
    void append(std::span<const uint64_t> offsets, std::span<const uint32_t> pointers);
    /// Functional warming in the open dispatch: rays of the frame that are not timed (the
    /// density rule's warm-up rows, README "Ray density") pass their lines through the shared
    /// caches (warm_lines, CacheHierarchy::warm_shared: no cycles, no statistics, no DRAM
    /// bandwidth) when the first wave holding a ray appended after them starts, or at the
    /// dispatch's end. With a static distribution waves do not start in ray order, so a block
    /// is applied when the first wave past it starts on any CU. The lines must have the
    /// frame's base_address.
    void warm(std::shared_ptr<const WarmLines> lines);
    /// warm(warm_lines(offsets, pointers, the dispatch's base_address)).
    void warm(std::span<const uint64_t> offsets, std::span<const uint32_t> pointers);
    /// Runs the open dispatch to its end and returns its report.
    TimingReport end_dispatch();
    /// The frame so far: every ended dispatch summed (cycles add up; unique_lines over the
    /// frame).
    TimingReport frame() const;
    const ScaledGpu& gpu() const;

  private:
    explicit FrameSimulator(std::unique_ptr<Simulator> simulator);
    std::unique_ptr<Simulator> m_simulator;
};

/// The frame of `dispatches` in order; reference rays: the largest dispatch's.
struct FrameReport {
    std::vector<TimingReport> dispatches;
    TimingReport frame;
};
FrameReport simulate_frame(std::span<const InstructionStreams> dispatches,
                           const TimingConfig& config);

/// Runs the model on one dispatch (a one-dispatch frame; gpu.scale "auto" is sized by its
/// rays). Deterministic: the same streams and configuration give the same report,
/// bit for bit. Throws std::invalid_argument for malformed streams (validate_streams) or an
/// invalid configuration (TimingConfig::validate). When `records` is given, one record per
/// wave instruction is appended, in the order the results come back.
TimingReport simulate(const InstructionStreams& streams, const TimingConfig& config,
                      std::vector<WaveInstructionRecord>* records = nullptr);

}  // namespace bvhsim::timing
