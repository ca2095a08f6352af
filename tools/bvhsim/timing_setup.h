// The timing model's options (--timing-config F, --gpu-scale, --no-timing, --sensitivity)
// shared by the subcommands, and the library functions that turn traced batches and traces
// into the model's frames, under the CLI's names.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "bvhsim/timing/time_frame.h"
#include "bvhsim/timing/timing_config.h"
#include "bvhsim/traces/trace_frame.h"
#include "bvhsim/traversal/density_tiles.h"
#include "bvhsim/traversal/timing_streams.h"
#include "cli_args.h"

namespace bvhsim::cli {

/// --timing-config F (a JSON file of isa_model/timing/README.md's keys; missing keys keep the
/// RDNA2 defaults), --gpu-scale auto|F and, with `allow_off` (the renders), --no-timing and
/// --sensitivity.
void add_timing_options(OptionParser& options, bool allow_off);

/// --timing-density frame|run (the commands that trace their own rays: timing, render, sweep).
void add_density_option(OptionParser& options);
/// The --timing-density the options give (default frame); throws UsageError otherwise.
traversal::TimingDensity timing_density_from(const OptionParser& options);

/// "auto" (timing::kGpuScaleAuto) or a number in (0, 64]; throws UsageError otherwise.
double parse_gpu_scale(const std::string& text);

/// The configuration the options ask for, or nullopt with --no-timing.
std::optional<timing::TimingConfig> timing_from(const OptionParser& options);

/// Reads a configuration file; throws UsageError naming the file and the problem.
timing::TimingConfig load_timing_config(const std::string& path);

using timing::time_frame;
using traces::append_block_streams;
using traces::trace_frame;
using traces::TraceFrameBuilder;
using traversal::append_streams;

}  // namespace bvhsim::cli
