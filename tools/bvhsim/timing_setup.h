// The timing model's options (--timing-config F, --no-timing) shared by the subcommands, and
// the streams of traced batches turned into the model's input.
#pragma once

#include <optional>
#include <span>
#include <string>

#include "bvh_traverse.h"
#include "bvhsim/cli_args.h"
#include "bvhsim/timing/instruction_streams.h"
#include "bvhsim/timing/timing_config.h"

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

/// Appends a batch's streams; `lod` becomes true when any ray issues the extended instruction.
void append_streams(timing::InstructionStreams& streams, std::span<const BvhTraversalRay> rays,
                    std::span<const uint64_t> offsets, std::span<const uint32_t> pointers);

}  // namespace bvhsim::cli
