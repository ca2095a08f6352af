// `bvhsim sweep` as cells, end to end: --list-cells (one content key per row, changed only by
// what changes the row), --cell KEY (one cell's run directory and record) and --assemble (the
// table from the records, the single-process sweep's own table), and their bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/cli_harness.h"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// A small grid: cornell, AO at two lengths and path tracing, T = 0 and 30, two spps.
const std::string kGrid =
    "sweep --scenes cornell --modes ao,pt --angles 0,30 --ao-lengths 0.3,auto --spps 1,2 "
    "--size 16x12 --ao-rays 2 --max-bounces 2";
// No FLIP (a Python process per run): its columns are null, everything else is compared.
const std::string kNoFlip = "BVHSIM_FLIP_SCRIPT=/nonexistent/flip_mean.py";
// Columns that measure the run rather than its result (wall-clock time).
const std::set<std::string> kWallClock = {"traversal_seconds_exact", "traversal_seconds_lod",
                                          "relative_time"};

using bvhsim::test::CommandRun;

fs::path scratch(const std::string& name) {
    return bvhsim::test::scratch("sweep_cells", name);
}

std::string read_text(const fs::path& file) {
    return bvhsim::test::slurp(file);
}

CommandRun run(const std::string& args, const fs::path& dir) {
    return bvhsim::test::run_bvhsim(args, {.dir = dir, .env = kNoFlip});
}

std::vector<Json> list_cells(const std::string& grid, const fs::path& dir) {
    const CommandRun r = run(grid + " --list-cells", dir);
    EXPECT_EQ(r.status, 0) << r.err;
    std::vector<Json> cells;
    std::stringstream lines(r.out);
    for (std::string line; std::getline(lines, line);) cells.push_back(Json::parse(line));
    return cells;
}

std::vector<std::string> keys_of(const std::vector<Json>& cells) {
    std::vector<std::string> keys;
    for (const auto& cell : cells) keys.push_back(cell["key"]);
    return keys;
}

// table.csv's lines with the wall-clock columns blanked.
std::vector<std::string> csv_without_wall_clock(const fs::path& file) {
    std::vector<std::string> lines;
    std::stringstream text(read_text(file));
    std::vector<bool> wall;
    for (std::string line; std::getline(text, line);) {
        std::stringstream cells(line);
        std::string cell, kept;
        for (size_t i = 0; std::getline(cells, cell, ','); ++i) {
            if (lines.empty()) wall.push_back(kWallClock.count(cell) != 0);
            kept += (i ? "," : "") + (i < wall.size() && wall[i] && !lines.empty() ? "" : cell);
        }
        lines.push_back(kept);
    }
    return lines;
}

TEST(SweepCells, ListsOneKeyPerRowInTableOrderAndWritesNothing) {
    const fs::path dir = scratch("list");
    const auto cells = list_cells(kGrid + " --out " + (dir / "s").string(), dir);
    ASSERT_EQ(cells.size(), 12u);  // ao: 2 lengths x 2 spps x 2 angles; pt: 2 spps x 2 angles
    EXPECT_FALSE(fs::exists(dir / "s")) << "listing writes nothing";
    std::set<std::string> keys, batches;
    for (size_t i = 0; i < cells.size(); ++i) {
        const auto& c = cells[i];
        EXPECT_EQ(c["index"], i);
        const std::string key = c["key"];
        EXPECT_EQ(key.size(), 32u);
        EXPECT_EQ(key.find_first_not_of("0123456789abcdef"), std::string::npos) << key;
        keys.insert(key);
        batches.insert(c["batch"].get<std::string>());
        EXPECT_EQ(c["settings"]["spp"], c["spp"]);
        EXPECT_EQ(c["settings"]["angle_degrees"], c["angle"]);
        EXPECT_TRUE(c["shared"].empty()) << "no reference, no shared renders";
    }
    EXPECT_EQ(keys.size(), cells.size());
    EXPECT_EQ(batches.size(), 6u) << "one exact render per (mode, length, spp), both angles";
    EXPECT_EQ(cells[0]["run_dir"], "runs/cornell_ao_L0.3_S1_T0");
    EXPECT_EQ(cells[11]["run_dir"], "runs/cornell_pt_S2_T30");
    EXPECT_EQ(keys_of(list_cells(kGrid, dir)), keys_of(cells)) << "keys are stable";
}

TEST(SweepCells, KeysChangeExactlyWithWhatChangesTheRow) {
    const fs::path dir = scratch("keys");
    const auto base = keys_of(list_cells(kGrid, dir));
    // Not part of any result: threads, output and cache directories.
    EXPECT_EQ(keys_of(list_cells(kGrid + " --threads 1 --out elsewhere --cache-dir c", dir)), base);
    // Another angle: the T = 0 cells keep their keys, the T = 20 ones are new.
    const auto cells = list_cells(kGrid, dir);
    const auto angled = list_cells(
        "sweep --scenes cornell --modes ao,pt --angles 0,20 --ao-lengths 0.3,auto --spps 1,2 "
        "--size 16x12 --ao-rays 2 --max-bounces 2",
        dir);
    ASSERT_EQ(angled.size(), cells.size());
    for (size_t i = 0; i < cells.size(); ++i)
        EXPECT_EQ(cells[i]["key"] == angled[i]["key"], cells[i]["angle"] == 0) << i;
    // --max-bounces changes path tracing only.
    const auto bounced = list_cells(kGrid + " --max-bounces 3", dir);
    for (size_t i = 0; i < cells.size(); ++i)
        EXPECT_EQ(cells[i]["key"] == bounced[i]["key"], cells[i]["mode"] == "ao") << i;
    // The image size, the seed, the timing model and the reference change every cell.
    for (const char* change :
         {" --size 16x10", " --seed 3", " --no-timing", " --gpu-scale 0.5", " --reference-spp 4"}) {
        const auto changed = keys_of(list_cells(kGrid + change, dir));
        for (size_t i = 0; i < base.size(); ++i) EXPECT_NE(changed[i], base[i]) << change;
    }
}

TEST(SweepCells, CellsRunApartAssembleTheSingleProcessTable) {
    const fs::path dir = scratch("assemble");
    const std::string grid = kGrid + " --reference-spp 4 --bias-spp 2 --seeds 2";
    const CommandRun whole = run(
        grid + " --cache-dir " + (dir / "c1").string() + " --out " + (dir / "whole").string(), dir);
    ASSERT_EQ(whole.status, 0) << whole.err;
    const std::string table = read_text(dir / "whole" / "table.csv");
    const std::string json = read_text(dir / "whole" / "table.json");
    // Assembling the sweep's own records gives its table back, byte for byte.
    const CommandRun again = run(grid + " --assemble --out " + (dir / "whole").string(), dir);
    ASSERT_EQ(again.status, 0) << again.err;
    EXPECT_EQ(read_text(dir / "whole" / "table.csv"), table);
    EXPECT_EQ(read_text(dir / "whole" / "table.json"), json);

    // Every cell in a process of its own (and two of them together), each with an empty cache,
    // into one directory; the assembled table equals the sweep's in every counter and error.
    const auto cells = list_cells(grid, dir);
    const fs::path apart = dir / "apart";
    std::vector<std::string> calls = {cells[0]["key"].get<std::string>() + "," +
                                      cells[1]["key"].get<std::string>()};
    for (size_t i = 2; i < cells.size(); ++i) calls.push_back(cells[i]["key"]);
    for (size_t i = 0; i < calls.size(); ++i) {
        const fs::path cache = dir / ("c_" + std::to_string(i));
        const CommandRun r = run(grid + " --cell " + calls[i] + " --cache-dir " + cache.string() +
                                     " --out " + apart.string(),
                                 dir);
        ASSERT_EQ(r.status, 0) << r.err;
    }
    for (const auto& cell : cells) {
        EXPECT_TRUE(fs::exists(apart / cell["run_dir"].get<std::string>() / "stats.json"));
        EXPECT_TRUE(fs::exists(apart / "cells" / cell["key"].get<std::string>() / "row.json"));
    }
    const CommandRun assembled = run(grid + " --assemble --out " + apart.string(), dir);
    ASSERT_EQ(assembled.status, 0) << assembled.err;
    EXPECT_EQ(csv_without_wall_clock(apart / "table.csv"),
              csv_without_wall_clock(dir / "whole" / "table.csv"));
    const auto a = Json::parse(read_text(apart / "table.json"));
    const auto w = Json::parse(json);
    EXPECT_EQ(a["columns"], w["columns"]);
    EXPECT_EQ(a["base_settings"], w["base_settings"]);
    ASSERT_EQ(a["rows"].size(), cells.size());
    for (size_t i = 0; i < cells.size(); ++i) {
        EXPECT_EQ(a["rows"][i]["lod_bias_relmse"], w["rows"][i]["lod_bias_relmse"]) << i;
        EXPECT_EQ(a["rows"][i]["cycles_lod"], w["rows"][i]["cycles_lod"]) << i;
    }
}

TEST(SweepCells, BadRequestsExitTwoWithOneLine) {
    const fs::path dir = scratch("bad");
    const auto cells = list_cells(kGrid, dir);
    const std::string key = cells[0]["key"];
    fs::create_directories(dir / "foreign");
    std::ofstream(dir / "foreign" / "notes.txt") << "not a sweep\n";
    const std::string out = " --out " + (dir / "o").string();
    const std::string cases[] = {
        kGrid + " --cell 0123" + out,
        kGrid + " --cell " + key + ",xyz" + out,
        kGrid + " --cell 0123456789abcdef0123456789abcdef" + out,
        kGrid + " --cell " + key + " --assemble" + out,
        kGrid + " --list-cells --assemble" + out,
        kGrid + " --assemble" + out,  // no cell has a result there
        kGrid + " --cell " + key + " --out " + (dir / "foreign").string(),
    };
    for (const auto& args : cases) {
        const CommandRun r = run(args, dir);
        EXPECT_EQ(r.status, 2) << args;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
        EXPECT_FALSE(fs::exists(dir / "o" / "table.csv")) << args;
        EXPECT_FALSE(fs::exists(dir / "o" / "runs")) << args;
    }
    EXPECT_EQ(read_text(dir / "foreign" / "notes.txt"), "not a sweep\n");
}

TEST(SweepCells, AnUnloadableSceneFailsItsOwnCellsOnly) {
    const fs::path dir = scratch("unloadable");
    const std::string bad =
        (fs::path(BVHSIM_SOURCE_DIR) / "tests" / "data" / "bad_input" / "broken_json.gltf")
            .string();
    const std::string grid = "sweep --scenes cornell," + bad +
                             " --modes ao --angles 0,30 --size 16x12 --spp 1 --ao-rays 2";
    const auto cells = list_cells(grid, dir);
    ASSERT_EQ(cells.size(), 4u);
    std::set<std::string> keys;
    for (const auto& c : cells) {
        keys.insert(c["key"].get<std::string>());
        EXPECT_EQ(c.contains("error"), c["scene"] != "cornell") << c.dump();
    }
    EXPECT_EQ(keys.size(), 4u);
    // Its cell fails with the load error; a good cell of the same grid runs.
    const CommandRun failed = run(
        grid + " --cell " + cells[2]["key"].get<std::string>() + " --out " + (dir / "o").string(),
        dir);
    EXPECT_EQ(failed.status, 2);
    EXPECT_EQ(std::count(failed.err.begin(), failed.err.end(), '\n'), 1) << failed.err;
    EXPECT_NE(failed.err.find(cells[2]["error"].get<std::string>()), std::string::npos)
        << failed.err;
    const CommandRun good = run(
        grid + " --cell " + cells[0]["key"].get<std::string>() + " --out " + (dir / "o").string(),
        dir);
    EXPECT_EQ(good.status, 0) << good.err;
    // The whole sweep fails before any work.
    const CommandRun whole = run(grid + " --out " + (dir / "whole").string(), dir);
    EXPECT_EQ(whole.status, 2);
    EXPECT_FALSE(fs::exists(dir / "whole"));
}

}  // namespace
