// sweep_options.h: the options of `bvhsim sweep` (docs/cli.md §2, §4), read into the study's
// grid (bvhsim/study/sweep_grid.h).
#pragma once

#include "bvhsim/study/sweep_grid.h"
#include "cli_args.h"

namespace bvhsim::cli {

using study::SweepCell;
using study::SweepGrid;

/// Declares the grid's lists: --scenes, --views, --modes, --angles, --ao-lengths, --spps,
/// --shadow-cones.
void add_sweep_grid_options(OptionParser& options);
/// Declares what every cell shares: the render, view and reference options.
void add_sweep_cell_options(OptionParser& options);

/// Reads and checks every grid option; throws UsageError before any scene is loaded.
SweepGrid sweep_grid_from(const OptionParser& options);

}  // namespace bvhsim::cli
