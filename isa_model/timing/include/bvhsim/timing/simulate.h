// The timing model's entry point (shared/DESIGN.md §9; the model in a page:
// isa_model/timing/README.md). It replays the instruction streams of waves of 32 rays and never
// computes an instruction's result.
#pragma once

#include <cstdint>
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

/// Runs the model. Deterministic: the same streams and configuration give the same report,
/// bit for bit. Throws std::invalid_argument for malformed streams (validate_streams) or an
/// invalid configuration (TimingConfig::validate). When `records` is given, one record per
/// wave instruction is appended, in the order the results come back.
TimingReport simulate(const InstructionStreams& streams, const TimingConfig& config,
                      std::vector<WaveInstructionRecord>* records = nullptr);

}  // namespace bvhsim::timing
