// The sweep's cell keys against its own registry of settings (sweep_settings()): every option
// `bvhsim sweep` declares is in the registry, and changing each alone changes the keys of
// exactly the cells the registry says (every cell, the path-tracing or the AO cells, the
// grid's shape, or none), so no cached or resumed cell can outlive a setting.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bvhsim/sweep_options.h"
#include "bvhsim/traversal/traversal_backend.h"

namespace {

namespace fs = std::filesystem;
using bvhsim::cli::CellKeyEffect;
using bvhsim::cli::OptionParser;
using bvhsim::cli::SweepSetting;

// AO and path tracing, T = 0 and 30: one cell of each mode and angle.
const std::vector<std::string> kBase = {
    "--scenes", "cornell", "--modes", "ao,pt",     "--angles", "0,30",          "--size",
    "16x12",    "--spp",   "1",       "--ao-rays", "2",        "--max-bounces", "2"};

fs::path scratch() {
    const fs::path dir = fs::path(BVHSIM_BINARY_DIR) / "test_tmp" / "sweep_settings";
    fs::create_directories(dir);
    // A timing configuration other than the default: one changed parameter.
    std::ofstream(dir / "timing.json") << R"({"gpu": {"clock_ghz": 2.0}})";
    return dir;
}

std::string with_dir(std::string text, const fs::path& dir) {
    const std::string mark = "{dir}";
    for (size_t at; (at = text.find(mark)) != std::string::npos;)
        text.replace(at, mark.size(), dir.string());
    return text;
}

std::vector<std::string> words(const std::string& text) {
    std::vector<std::string> out;
    std::string word;
    for (char c : text + " ") {
        if (c != ' ') {
            word += c;
        } else if (!word.empty()) {
            out.push_back(word);
            word.clear();
        }
    }
    return out;
}

struct Cell {
    std::string key, mode;
};

std::vector<Cell> cells_of(const std::vector<std::string>& args) {
    OptionParser options("sweep", "");
    bvhsim::cli::add_sweep_options(options);
    const std::vector<std::string_view> views(args.begin(), args.end());
    EXPECT_TRUE(options.parse(views));
    std::vector<Cell> out;
    for (const auto& cell : bvhsim::study::grid_cells(bvhsim::cli::sweep_grid_from(options), true))
        out.push_back({cell.key, bvhsim::render::mode_name(cell.settings.mode)});
    return out;
}

std::vector<std::string> base_with(const std::string& extra) {
    std::vector<std::string> args = kBase;
    for (auto& word : words(extra)) args.push_back(word);
    return args;
}

bool affected(CellKeyEffect effect, const std::string& mode) {
    switch (effect) {
        case CellKeyEffect::kEveryCell:
            return true;
        case CellKeyEffect::kPathTracing:
            return mode == "pt";
        case CellKeyEffect::kAmbientOcclusion:
            return mode == "ao";
        default:
            return false;
    }
}

TEST(SweepSettings, EveryDeclaredOptionIsInTheRegistryOnce) {
    OptionParser options("sweep", "");
    bvhsim::cli::add_sweep_options(options);
    std::vector<std::string> declared = options.names(), registered;
    for (const SweepSetting& s : bvhsim::cli::sweep_settings()) registered.push_back(s.option);
    std::sort(declared.begin(), declared.end());
    std::sort(registered.begin(), registered.end());
    EXPECT_EQ(std::adjacent_find(registered.begin(), registered.end()), registered.end());
    EXPECT_EQ(registered, declared) << "a sweep option without a registry row, or a stale row";
}

TEST(SweepSettings, EachSettingAloneChangesTheKeysOfTheCellsItChanges) {
    const fs::path dir = scratch();
    const auto backends = bvhsim::traversal::backend_names();
    for (const SweepSetting& s : bvhsim::cli::sweep_settings()) {
        SCOPED_TRACE(std::string("--") + s.option);
        if (std::string(s.option) == "backend" &&
            std::find(backends.begin(), backends.end(), s.other_value) == backends.end())
            continue;  // built without that backend
        const auto before = cells_of(base_with(s.needs));
        std::string change = std::string(s.needs) + " --" + s.option;
        if (*s.other_value) change += " " + with_dir(s.other_value, dir);
        const auto after = cells_of(base_with(change));
        if (s.effect == CellKeyEffect::kGridShape) {
            std::vector<std::string> old_keys, new_keys;
            for (const auto& c : before) old_keys.push_back(c.key);
            for (const auto& c : after) new_keys.push_back(c.key);
            EXPECT_NE(new_keys, old_keys) << "another grid has other cells";
            continue;
        }
        ASSERT_EQ(after.size(), before.size());
        for (size_t i = 0; i < before.size(); ++i)
            EXPECT_EQ(after[i].key != before[i].key, affected(s.effect, before[i].mode))
                << "cell " << i << " (" << before[i].mode << ")";
    }
}

}  // namespace
