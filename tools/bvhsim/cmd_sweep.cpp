// bvhsim sweep: a grid of scenes x views x modes x AO lengths x spps x angles, one row per LOD
// render, in one CSV and one JSON table (docs/cli.md §2). Each row is a cell with a content key
// (bvhsim/study/sweep_grid.h); the whole sweep runs every cell and assembles the table from their
// records, and the same steps are commands of their own (docs/cli.md §4): --list-cells, --cell KEY
// (one cell's run directory and record) and --assemble (the table from the records), which
// scripts/cluster_sweep.py drives on a Dask cluster.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>

#include "bvhsim/cli_args.h"
#include "bvhsim/progress_bar.h"
#include "bvhsim/render/output_dir.h"
#include "bvhsim/render/render_report.h"
#include "bvhsim/study/sweep_runner.h"
#include "bvhsim/study/sweep_table.h"
#include "bvhsim/sweep_options.h"

namespace bvhsim::cli {
namespace {

using Json = nlohmann::ordered_json;
using namespace study;  // NOLINT(google-build-using-namespace): the study's grid, runner and table
namespace fs = std::filesystem;

std::vector<const SweepCell*> all_of(const std::vector<SweepCell>& cells) {
    std::vector<const SweepCell*> out;
    for (const auto& cell : cells) out.push_back(&cell);
    return out;
}

// The table of `cells` from their records under `dir` (what the single-process sweep writes,
// whichever process ran each cell).
void assemble(const fs::path& dir, const SweepGrid& grid, const std::vector<SweepCell>& cells) {
    Json rows = Json::array();
    std::string backend;
    for (const auto& cell : cells) {
        const Json record = read_cell_record(dir, cell.key, cell.name);
        if (backend.empty()) backend = record["backend"].get<std::string>();
        rows.push_back(record["row"]);
    }
    const Json meta = {{"backend", backend},
                       {"threads", grid.threads},
                       {"base_settings", render::settings_json(grid.base)}};
    write_tables(dir, meta, rows);
}

// --cell: the keys, 32 hex digits each.
std::vector<std::string> cell_keys(const OptionParser& options) {
    std::vector<std::string> keys;
    for (const std::string& key : split_list(options.get("cell"))) {
        const bool hex = key.size() == 32 && std::all_of(key.begin(), key.end(), [](char c) {
                             return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
                         });
        if (!hex) throw UsageError("--cell expects keys of 32 hex digits, got '" + key + "'");
        keys.push_back(key);
    }
    if (keys.empty()) throw UsageError("--cell is empty");
    return keys;
}

// The cells --cell names, in grid order; an unknown key is a UsageError that says why a key
// may be missing here (a scene this machine could not load).
std::vector<const SweepCell*> named_cells(const std::vector<SweepCell>& cells,
                                          const std::vector<std::string>& keys) {
    const std::set<std::string> wanted(keys.begin(), keys.end());
    std::vector<const SweepCell*> out;
    std::set<std::string> found;
    for (const auto& cell : cells)
        if (wanted.count(cell.key)) {
            out.push_back(&cell);
            found.insert(cell.key);
        }
    for (const auto& key : keys) {
        if (found.count(key)) continue;
        std::string why;
        for (const auto& cell : cells)
            if (!cell.error.empty()) {
                why = "; scene '" + cell.scene + "' could not be loaded here: " + cell.error;
                break;
            }
        throw UsageError("no cell " + key + " in this grid (--list-cells lists them)" + why);
    }
    return out;
}

// --cell and --assemble write into --out as it is: it must be new, empty or a sweep's.
fs::path sweep_output_dir(const std::string& text) {
    const fs::path dir(text);
    std::error_code error;
    if (fs::exists(dir, error)) {
        const bool ours = fs::is_directory(dir, error) &&
                          (fs::is_empty(dir, error) || fs::exists(dir / "cells", error) ||
                           fs::exists(dir / "table.json", error));
        if (!ours)
            throw UsageError("--out " + text +
                             " exists and is not a sweep's output directory; not writing there");
    }
    return dir;
}

int list_cells(const SweepGrid& grid) {
    for (const auto& cell : grid_cells(grid, false))
        std::printf("%s\n", cell_json(cell).dump().c_str());
    return 0;
}

int run_named(const SweepGrid& grid, const OptionParser& options, const std::string& out) {
    const auto wanted = cell_keys(options);
    const fs::path dir = sweep_output_dir(out);
    const auto cells = grid_cells(grid, false);
    ProgressBar bar("sweep");
    run_cells(grid, named_cells(cells, wanted), dir, bar);
    return 0;
}

int assemble_only(const SweepGrid& grid, const std::string& out) {
    const fs::path dir = sweep_output_dir(out);
    assemble(dir, grid, grid_cells(grid, false));
    std::printf("table: %s/table.csv, %s/table.json\n", out.c_str(), out.c_str());
    return 0;
}

}  // namespace

int run_sweep(Args args) {
    OptionParser options("sweep", "--scenes S[,S..] --modes ao,pt --angles T[,T..] --out DIR");
    add_sweep_options(options);
    if (!options.parse(args)) return 0;

    const SweepGrid grid = sweep_grid_from(options);
    const int steps =
        options.flag_set("list-cells") + options.has("cell") + options.flag_set("assemble");
    if (steps > 1) throw UsageError("give one of --list-cells, --cell and --assemble");
    if (options.flag_set("list-cells")) return list_cells(grid);
    if (options.has("cell")) return run_named(grid, options, options.get("out"));
    if (options.flag_set("assemble")) return assemble_only(grid, options.get("out"));

    // The whole grid: every cell, then the table from their records, all in a staging folder
    // that replaces --out at the end.
    const auto cells = grid_cells(grid, true);  // a bad scene or view fails before any work
    render::StagedDirectory staging(options.get("out"));
    ProgressBar bar("sweep");
    run_cells(grid, all_of(cells), staging.path(), bar);
    assemble(staging.path(), grid, cells);
    output::check_stdout();  // the rows printed meanwhile: a failed stdout keeps --out away
    staging.commit();
    std::printf("table: %s/table.csv, %s/table.json\n", staging.target().c_str(),
                staging.target().c_str());
    return 0;
}

}  // namespace bvhsim::cli
