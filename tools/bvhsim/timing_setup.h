// The timing model's options (--timing-config F, --no-timing) shared by the subcommands, and
// the streams of traced batches turned into the model's input.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "bvh_traverse.h"
#include "cli_args.h"
#include "bvhsim/timing/instruction_streams.h"
#include "bvhsim/timing/timing_config.h"
#include "bvhsim/timing/timing_report.h"
#include "bvhsim/traces/trace_reader.h"

namespace bvhsim::cli {

/// --timing-config F (a JSON file of isa_model/timing/README.md's keys; missing keys keep the
/// RDNA2 defaults), --gpu-scale auto|F and, with `allow_off` (the renders), --no-timing and
/// --sensitivity.
void add_timing_options(OptionParser& options, bool allow_off);

/// "auto" (timing::kGpuScaleAuto) or a number in (0, 64]; throws UsageError otherwise.
double parse_gpu_scale(const std::string& text);

/// The configuration the options ask for, or nullopt with --no-timing.
std::optional<timing::TimingConfig> timing_from(const OptionParser& options);

/// Reads a configuration file; throws UsageError naming the file and the problem.
timing::TimingConfig load_timing_config(const std::string& path);

/// Appends a trace block's streams, each ray's range read (if any) after its stream.
void append_block_streams(timing::InstructionStreams& streams, const traces::TraceBlock& block);

/// Adds a trace's blocks of rays of `ray_type` ("all": every block) to a frame: one streams
/// object per dispatch, in trace order.
class TraceFrameBuilder {
  public:
    explicit TraceFrameBuilder(std::string ray_type) : m_ray_type(std::move(ray_type)) {}
    void add(const traces::TraceBlock& block);
    std::vector<timing::InstructionStreams>& frame() { return m_frame; }

  private:
    std::string m_ray_type;
    std::vector<timing::InstructionStreams> m_frame;
    bool m_have_dispatch = false;
    uint32_t m_dispatch = 0;
};

/// A trace file's frame (TraceFrameBuilder over every block). Throws UsageError when no block
/// matches.
std::vector<timing::InstructionStreams> trace_frame(const std::string& path,
                                                    const std::string& ray_type);

/// The whole frame on one machine, gpu.scale "auto" sized by its first dispatch's rays.
timing::TimingReport time_frame(const std::vector<timing::InstructionStreams>& frame,
                                const timing::TimingConfig& config);

/// Appends a batch's streams; `lod` becomes true when any ray issues the extended instruction.
void append_streams(timing::InstructionStreams& streams, std::span<const BvhTraversalRay> rays,
                    std::span<const uint64_t> offsets, std::span<const uint32_t> pointers);

}  // namespace bvhsim::cli
