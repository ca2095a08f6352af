// sweep_options.h: the options of `bvhsim sweep` (docs/cli.md §2, §4), read into the study's
// grid (bvhsim/study/sweep_grid.h).
#pragma once

#include <span>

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

/// Declares every option of `bvhsim sweep`: the grid's, the cells', and the steps
/// (--out, --list-cells, --cell, --assemble).
void add_sweep_options(OptionParser& options);

/// Reads and checks every grid option; throws UsageError before any scene is loaded.
SweepGrid sweep_grid_from(const OptionParser& options);

/// What changing one option of `bvhsim sweep` alone does to the cells' content keys
/// (bvhsim/study/sweep_grid.h): a key must change exactly when the cell's row or run
/// directory can.
enum class CellKeyEffect {
    kNone,              ///< changes no result (where it runs, where it writes, how many threads)
    kEveryCell,         ///< changes every cell's row or run directory
    kPathTracing,       ///< changes the path-tracing cells only
    kAmbientOcclusion,  ///< changes the AO cells only
    kGridShape,         ///< changes which cells the grid has (a list of the grid)
};

/// One row of the registry of every sweep option.
struct SweepSetting {
    const char* option;       ///< without the leading dashes
    const char* other_value;  ///< a value that differs from the default ("" for a flag);
                              ///< {dir} stands for a scratch folder the caller provides
    CellKeyEffect effect;
    const char* needs = "";  ///< options it has an effect only beside ("--reference-spp 4")
};

/// Every option add_sweep_options declares, once, with what it changes. A new sweep option
/// must be added here (a test checks that the registry and the declared options agree, and
/// that each option changes the keys exactly as its row says).
std::span<const SweepSetting> sweep_settings();

}  // namespace bvhsim::cli
