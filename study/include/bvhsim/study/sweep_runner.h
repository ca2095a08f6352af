// sweep_runner.h: runs cells of a `bvhsim sweep` grid in one process (the whole grid, or the
// cells --cell names). Consecutive cells share what they have in common: a scene is loaded and
// built once, a group's converged reference is obtained once, a batch's exact, noise-floor and
// repeated exact renders are made once, and each LOD bias render once (docs/cli.md §4). Every
// cell leaves its run directory (runs/<name>/, as `bvhsim render` writes it) and its record
// (cells/<key>/row.json) under the output directory, each written whole or not at all.
#pragma once

#include <filesystem>
#include <vector>

#include "bvhsim/render/progress.h"
#include "bvhsim/study/sweep_grid.h"

namespace bvhsim::study {

/// Runs `cells` (a subsequence of grid_cells(grid), in grid order) and writes their outputs
/// under `out`, reporting each render to `progress`. A cell whose scene could not be loaded
/// throws its error (std::invalid_argument).
void run_cells(const SweepGrid& grid, const std::vector<const SweepCell*>& cells,
               const std::filesystem::path& out, render::Progress& progress);

}  // namespace bvhsim::study
