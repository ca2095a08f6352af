// sweep_runner.h: runs cells of a `bvhsim sweep` grid in one process (the whole grid, or the
// cells --cell names). Consecutive cells share what they have in common: a scene is loaded and
// built once, and the cells' comparison plan (render/comparison_plan.h) obtains a group's
// converged reference once, makes a batch's exact, noise-floor and repeated exact renders once,
// and each LOD bias render once (docs/cli.md §4). Every
// cell leaves its run directory (runs/<name>/, as `bvhsim render` writes it) and its record
// (cells/<key>/row.json) under the output directory, each written whole or not at all.
#pragma once

#include <filesystem>
#include <vector>

#include "bvhsim/render/comparison_plan.h"
#include "bvhsim/render/progress.h"
#include "bvhsim/study/sweep_grid.h"

namespace bvhsim::study {

/// The comparison each cell asks for, in order (render::plan_comparisons with
/// PlanLayout::kGrid plans them): its LOD settings, the grid's shadow cone for the exact
/// renders, its batch and group, and its progress labels.
std::vector<render::ComparisonRequest> cell_requests(const SweepGrid& grid,
                                                     const std::vector<const SweepCell*>& cells);

/// Runs `cells` (a subsequence of grid_cells(grid), in grid order) and writes their outputs
/// under `out`, reporting each render to `progress`. A cell whose scene could not be loaded
/// throws its error (std::invalid_argument).
void run_cells(const SweepGrid& grid, const std::vector<const SweepCell*>& cells,
               const std::filesystem::path& out, render::Progress& progress);

}  // namespace bvhsim::study
