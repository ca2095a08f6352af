// `bvhsim render` and `bvhsim sweep` end to end: outputs and stable stats keys on a small
// scene, and bad options -> exit 2 with one line on stderr and nothing left behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct CommandRun {
    int status;
    std::string err;
};

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(BVHSIM_BINARY_DIR) / "test_tmp" / "render_command" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

CommandRun run(const std::string& args, const fs::path& dir) {
    const fs::path err = dir / "stderr.txt";
    const std::string command = std::string(BVHSIM_EXE) + " " + args + " > " +
                                (dir / "stdout.txt").string() + " 2> " + err.string();
    const int raw = std::system(command.c_str());
    std::ifstream in(err);
    std::stringstream text;
    text << in.rdbuf();
    return {WEXITSTATUS(raw), text.str()};
}

// Everything in `dir` except the captured stdout/stderr.
std::vector<std::string> leftovers(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (name != "stdout.txt" && name != "stderr.txt") names.push_back(name);
    }
    return names;
}

TEST(RenderCommand, WritesImagesAndStableStats) {
    const fs::path dir = scratch("ok");
    const fs::path out = dir / "r";
    const CommandRun r = run(
        "render --scene cornell --mode pt --angle 30 --spp 1 --size 32x18 --out " + out.string(),
        dir);
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* name : {"exact.exr", "exact.png", "lod.exr", "lod.png", "noise_floor.png",
                             "difference.png", "heatmap_box_exact.png", "heatmap_box_lod.png",
                             "heatmap_tri_exact.png", "heatmap_tri_lod.png", "stats.json"})
        EXPECT_TRUE(fs::exists(out / name)) << name;
    const auto stats = nlohmann::json::parse(std::ifstream(out / "stats.json"));
    for (const char* side : {"exact", "lod"})
        for (const char* key : {"box_fetches", "tri_fetches", "range_fetches", "proxies", "rays",
                                "traversal_seconds", "by_ray_type"})
            EXPECT_TRUE(stats[side].contains(key)) << side << "." << key;
    for (const char* side : {"error", "noise_floor"})
        for (const char* key : {"rmse", "relmse", "relmse_eps", "flip_mean"})
            EXPECT_TRUE(stats[side].contains(key)) << side << "." << key;
    EXPECT_GT(stats["lod"]["range_fetches"].get<double>(), 0.0);
    // The frame-scale timing: regime per render, the modeled machine, cycles per ray type
    // adding up to the frame's cycles (every pass one dispatch).
    for (const char* side : {"exact", "lod"}) {
        for (const char* key : {"waves_per_slot", "total_over_balanced", "ra_utilisation",
                                "dram_bytes_per_cycle", "infinity_cache_hit_rate", "bound"})
            EXPECT_TRUE(stats[side]["regime"].contains(key)) << side << ".regime." << key;
        uint64_t by_type = 0;
        for (const auto& [type, cost] : stats[side]["by_ray_type"].items())
            by_type += cost["cycles"].get<uint64_t>();
        EXPECT_EQ(by_type, stats[side]["cycles"].get<uint64_t>()) << side;
    }
    EXPECT_EQ(stats["timing"]["dispatch"], "dynamic");
    EXPECT_EQ(stats["timing"]["compute_units"], 1);  // 32x18 x 1 spp: auto gives 1 CU
    EXPECT_GE(stats["timing"]["dispatches"]["exact"].get<int>(), 3);  // camera, shadow, bounce
    EXPECT_FALSE(stats.contains("sensitivity"));
    EXPECT_EQ(leftovers(dir), std::vector<std::string>{"r"}) << "no staging folder left";
}

TEST(RenderCommand, SensitivityBandHoldsTheNominal) {
    const fs::path dir = scratch("band");
    const fs::path out = dir / "r";
    const CommandRun r =
        run("render --scene cornell --mode ao --angle 30 --spp 1 --size 32x18 "
            "--gpu-scale 1 --sensitivity --out " +
                out.string(),
            dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto stats = nlohmann::json::parse(std::ifstream(out / "stats.json"));
    EXPECT_EQ(stats["timing"]["compute_units"], 72);
    const auto& band = stats["sensitivity"]["relative_cycles"];
    EXPECT_LE(band["min"].get<double>(), band["nominal"].get<double>());
    EXPECT_LE(band["nominal"].get<double>(), band["max"].get<double>());
    EXPECT_DOUBLE_EQ(band["nominal"].get<double>(), stats["relative"]["cycles"].get<double>());
    EXPECT_GE(stats["sensitivity"]["variants"].size(), 9u);
}

TEST(RenderCommand, BadOptionsExitTwoAndLeaveNothing) {
    const fs::path dir = scratch("bad");
    const std::string out = " --out " + (dir / "r").string();
    const std::string cases[] = {
        "render --size -4x10" + out,
        "render --size 0x10" + out,
        "render --spp 0" + out,
        "render --scene no_such_scene --size 8x8" + out,
        "render --mode xray" + out,
        "render --angle 95" + out,
        "render --backend vulkan --size 8x8 --scene single_triangle" + out,
        "render --scene single_triangle --size 8x8 --out /proc/bvhsim_cannot_write/r",
        "sweep --modes ao,xray" + out,
        "sweep --angles 5,x" + out,
        "render --gpu-scale 0" + out,
        "render --gpu-scale big" + out,
        "sweep --gpu-scale -1" + out,
        "timing --scene cornell --sensitivity",
    };
    for (const auto& args : cases) {
        const CommandRun r = run(args, dir);
        EXPECT_EQ(r.status, 2) << args;
        EXPECT_FALSE(r.err.empty()) << args;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
        EXPECT_TRUE(leftovers(dir).empty()) << args;
    }
}

TEST(SweepCommand, WritesOneRowPerRun) {
    const fs::path dir = scratch("sweep");
    const fs::path out = dir / "s";
    const CommandRun r =
        run("sweep --scenes cornell --modes ao,pt --angles 0,30 --ao-lengths 0.3,auto --spp 1 "
            "--size 24x16 --out " +
                out.string(),
            dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto table = nlohmann::json::parse(std::ifstream(out / "table.json"));
    ASSERT_EQ(table["rows"].size(), 6u);  // ao: 2 lengths x 2 angles, pt: 2 angles
    for (const auto& row : table["rows"]) {
        EXPECT_TRUE(fs::exists(out / row["run_dir"].get<std::string>() / "stats.json"));
        if (row["angle"] == 0) {
            EXPECT_EQ(row["relative_fetches"], 1.0);
            EXPECT_EQ(row["rmse"], 0.0);
        }
    }
    std::ifstream csv(out / "table.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header.rfind("scene,mode,angle,", 0), 0u);
    EXPECT_NE(header.find(",gpu_scale,waves_per_slot_lod,total_over_balanced_exact,"
                          "total_over_balanced_lod,bound_lod,relative_cycles_min,"
                          "relative_cycles_max,run_dir"),
              std::string::npos)
        << header;
}

}  // namespace
