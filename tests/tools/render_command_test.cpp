// `bvhsim render` and `bvhsim sweep` end to end: outputs and stable stats keys on a small
// scene, and bad options -> exit 2 with one line on stderr and nothing left behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tools/cli_harness.h"

namespace {

namespace fs = std::filesystem;

using bvhsim::test::CommandRun;

fs::path scratch(const std::string& name) {
    return bvhsim::test::scratch("render_command", name);
}

// `env`: variable assignments for the command (e.g. no FLIP where a test needs none).
CommandRun run(const std::string& args, const fs::path& dir, const std::string& env = "") {
    bvhsim::test::RunOptions options;
    options.dir = dir;
    options.env = env;
    return bvhsim::test::run_bvhsim(args, options);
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
    // The summary's costs are stats.json's (both come from the render field tables).
    const auto count = [&](const char* side, const char* key) {
        return std::to_string(stats[side][key].get<uint64_t>());
    };
    EXPECT_NE(r.out.find("  reads     exact " + count("exact", "node_reads") + "  lod " +
                         count("lod", "node_reads") + " (box " + count("lod", "box_instructions") +
                         ", tri " + count("lod", "tri_instructions") + ", range " +
                         count("lod", "range_reads") + ")"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("  cycles    exact " + count("exact", "cycles") + "  lod " +
                         count("lod", "cycles") + "  relative "),
              std::string::npos)
        << r.out;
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
        // Every timed node is at least a 64 B triangle node, at most a 128 B box32.
        const auto& memory = stats[side]["memory"];
        const double nodes_per_ray = stats["timing"]["dispatches"][side].get<double>() > 0
                                         ? memory["node_bytes_per_ray"].get<double>()
                                         : 0.0;
        EXPECT_GT(nodes_per_ray, 64.0) << side;
        EXPECT_LE(memory["dram_bytes"].get<uint64_t>(), memory["node_bytes"].get<uint64_t>() * 2)
            << side;
    }
    EXPECT_LT(stats["lod"]["memory"]["node_bytes"].get<uint64_t>(),
              stats["exact"]["memory"]["node_bytes"].get<uint64_t>());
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
        "render --scene cornell --size 8x8 --view nope" + out,
        "render --scene cornell --size 8x8 --camera 1,2,3" + out,
        "render --scene cornell --size 8x8 --camera 0,1,3,0,1,3,40" + out,
        "render --scene cornell --size 8x8 --camera 0,1,3,0,1,0,180" + out,
        "render --scene cornell --size 8x8 --camera 0,1,3,0,nan,0,40" + out,
        "render --scene cornell --size 8x8 --camera gltf:0" + out,
        "render --scene cornell --size 8x8 --view front --camera 0,1,3,0,1,0,40" + out,
        "sweep --scenes cornell --size 8x8 --views front,nope --spp 1 --angles 0" + out,
        "sweep --scenes cornell --size 8x8 --views front --view corner" + out,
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
        // The equal-cost axis: the frame's cycles x its scaled CUs / the full GPU's CUs.
        const auto stats = nlohmann::json::parse(
            std::ifstream(out / row["run_dir"].get<std::string>() / "stats.json"));
        const double share = stats["timing"]["compute_units"].get<double>() /
                             stats["timing"]["config"]["gpu"]["compute_units"].get<double>();
        EXPECT_DOUBLE_EQ(row["full_gpu_cycles_exact"].get<double>(),
                         row["cycles_exact"].get<double>() * share);
        EXPECT_DOUBLE_EQ(row["full_gpu_cycles_lod"].get<double>(),
                         row["cycles_lod"].get<double>() * share);
    }
    std::ifstream csv(out / "table.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header.rfind("scene,view,mode,angle,", 0), 0u);
    EXPECT_NE(header.find(",gpu_scale,waves_per_slot_lod,total_over_balanced_exact,"
                          "total_over_balanced_lod,bound_lod,relative_cycles_min,"
                          "relative_cycles_max,full_gpu_cycles_exact,full_gpu_cycles_lod,"
                          "relative_cycles_bounce0,relative_cycles_bounce1,relative_cycles_bounce2,"
                          "relative_cycles_bounce3,relative_cycles_bounce4plus,timing_density,"
                          "run_dir"),
              std::string::npos)
        << header;
}

nlohmann::json render_stats(const std::string& args, const std::string& name) {
    const fs::path dir = scratch(name);
    const CommandRun r = run("render --scene cornell --mode ao --angle 30 --spp 1 --size 24x16 " +
                                 args + " --out " + (dir / "r").string(),
                             dir);
    EXPECT_EQ(r.status, 0) << r.err;
    return nlohmann::json::parse(std::ifstream(dir / "r" / "stats.json"));
}

TEST(RenderCommand, TheViewGoesIntoStats) {
    const auto default_view = render_stats("", "view_default");
    EXPECT_EQ(default_view["view"]["name"], "front") << "the scene's first view";
    const auto corner = render_stats("--view corner", "view_corner");
    EXPECT_EQ(corner["view"]["name"], "corner");
    EXPECT_EQ(corner["view"]["fov_degrees"], 60.0);
    EXPECT_NE(corner["exact"]["fetches"], default_view["exact"]["fetches"]) << "another image";
    const auto camera = render_stats("--camera 0.5,1,3,0,0.8,-1,50", "view_camera");
    EXPECT_EQ(camera["view"]["name"], "camera");
    const std::vector<float> eye = camera["view"]["eye"], target = camera["view"]["target"];
    EXPECT_EQ(eye, (std::vector<float>{0.5f, 1.0f, 3.0f}));
    EXPECT_EQ(target, (std::vector<float>{0.0f, 0.8f, -1.0f}));
    EXPECT_EQ(camera["view"]["fov_degrees"], 50.0);
    // The same camera given explicitly gives the same render as the named view.
    const auto& v = corner["view"];
    char text[256];
    std::snprintf(text, sizeof text, "--camera %.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g",
                  v["eye"][0].get<double>(), v["eye"][1].get<double>(), v["eye"][2].get<double>(),
                  v["target"][0].get<double>(), v["target"][1].get<double>(),
                  v["target"][2].get<double>(), v["fov_degrees"].get<double>());
    const auto same = render_stats(text, "view_same");
    EXPECT_EQ(same["exact"]["fetches"], corner["exact"]["fetches"]);
    EXPECT_EQ(same["error"]["rmse"], corner["error"]["rmse"]);
}

TEST(SweepCommand, ViewsAreAGridDimension) {
    const fs::path dir = scratch("sweep_views");
    const fs::path out = dir / "s";
    const CommandRun r =
        run("sweep --scenes cornell --views front,corner --modes ao --angles 0,30 --spp 1 "
            "--size 24x16 --out " +
                out.string(),
            dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto table = nlohmann::json::parse(std::ifstream(out / "table.json"));
    ASSERT_EQ(table["rows"].size(), 4u);
    std::vector<std::string> views;
    for (const auto& row : table["rows"]) {
        views.push_back(row["view"]);
        const auto stats = nlohmann::json::parse(
            std::ifstream(out / row["run_dir"].get<std::string>() / "stats.json"));
        EXPECT_EQ(stats["view"]["name"], row["view"]);
    }
    EXPECT_EQ(views, (std::vector<std::string>{"front", "front", "corner", "corner"}));
    EXPECT_NE(table["rows"][0]["fetches_exact"], table["rows"][2]["fetches_exact"]);
}

TEST(ScenesCommand, ListsTwoNamedViewsPerSceneAndTheCourtyardAsDefault) {
    const fs::path dir = scratch("scenes");
    const CommandRun r = run("scenes --json", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto list = nlohmann::json::parse(std::ifstream(dir / "stdout.txt"));
    std::string default_scene;
    for (const auto& s : list["scenes"]) {
        SCOPED_TRACE(s["name"].get<std::string>());
        if (s["default"].get<bool>()) default_scene = s["name"];
        ASSERT_GE(s["views"].size(), 2u);
        for (const auto& v : s["views"]) {
            EXPECT_FALSE(v["name"].get<std::string>().empty());
            EXPECT_EQ(v["eye"].size(), 3u);
            EXPECT_EQ(v["target"].size(), 3u);
            EXPECT_GT(v["fov_degrees"].get<double>(), 0.0);
        }
    }
    EXPECT_EQ(default_scene, "courtyard");
}

}  // namespace

namespace {

// FLIP (a Python process per comparison) is not what these tests check.
const std::string kNoFlip = "BVHSIM_FLIP_SCRIPT=/nonexistent/flip_mean.py";

nlohmann::json stats_of(const fs::path& out) {
    return nlohmann::json::parse(std::ifstream(out / "stats.json"));
}

// A small AO render against a 16-spp reference cached in `cache`.
std::string reference_render(const fs::path& out, const fs::path& cache, const std::string& extra) {
    return "render --scene cornell --mode ao --spp 1 --size 24x16 --ao-rays 2 --no-timing "
           "--reference-spp 16 --cache-dir " +
           cache.string() + " --out " + out.string() + " " + extra;
}

TEST(ReferenceCommand, WritesReferenceErrorsAndKeepsTheOldKeys) {
    const fs::path dir = scratch("reference_keys");
    const CommandRun r =
        run(reference_render(dir / "r", dir / "cache", "--angle 30 --seeds 3 --bias-spp 8"), dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto stats = stats_of(dir / "r");
    for (const char* key : {"error", "noise_floor", "exact", "lod", "relative"})
        EXPECT_TRUE(stats.contains(key)) << key;
    for (const char* key : {"spp", "seed", "key", "reused"})
        EXPECT_TRUE(stats["reference"].contains(key)) << key;
    EXPECT_EQ(stats["reference"]["spp"], 16);
    EXPECT_NE(stats["reference"]["seed"], stats["settings"]["seed"]);
    for (const char* side : {"exact", "lod"}) {
        const auto& e = stats["vs_reference"][side];
        for (const char* key : {"rmse", "relmse", "flip_mean", "mean_bias"}) {
            EXPECT_TRUE(e.contains(key)) << side << "." << key;
            EXPECT_TRUE(e["ci95"].contains(key)) << side << ".ci95." << key;
        }
        EXPECT_EQ(e["seeds"], 3);
        EXPECT_GT(e["rmse"].get<double>(), 0.0) << "1 spp is noisy against 16 spp";
    }
    EXPECT_EQ(stats["lod_bias"]["spp"], 8);
    for (const char* key : {"rmse", "relmse", "flip_mean", "mean_bias"})
        EXPECT_TRUE(stats["lod_bias"].contains(key)) << key;
    EXPECT_LE(stats["lod_bias"]["mean_bias"].get<double>(), 0.0) << "AO proxies only occlude";
    EXPECT_TRUE(fs::exists(dir / "r" / "reference.exr"));
}

TEST(ReferenceCommand, AtAngleZeroLodErrorsEqualExactErrors) {
    const fs::path dir = scratch("reference_t0");
    for (const char* mode : {"ao", "pt"}) {
        const fs::path out = dir / mode;
        const CommandRun r = run(
            reference_render(out, dir / "cache", std::string("--angle 0 --seeds 2 --mode ") + mode),
            dir);
        ASSERT_EQ(r.status, 0) << r.err;
        const auto stats = stats_of(out);
        EXPECT_EQ(stats["vs_reference"]["lod"], stats["vs_reference"]["exact"]) << mode;
        EXPECT_EQ(stats["settings"]["mode"], mode);
    }
}

TEST(ReferenceCommand, CacheIsHitOnARerunAndMissedWhenAKeyedSettingChanges) {
    const fs::path dir = scratch("reference_cache");
    const fs::path cache = dir / "cache";
    auto render = [&](const std::string& extra) {
        const CommandRun r = run(reference_render(dir / "r", cache, extra), dir, kNoFlip);
        EXPECT_EQ(r.status, 0) << extra << ": " << r.err;
        return stats_of(dir / "r");
    };
    const auto first = render("--angle 30");
    EXPECT_FALSE(first["reference"]["reused"].get<bool>());
    const auto again = render("--angle 30");
    EXPECT_TRUE(again["reference"]["reused"].get<bool>());
    EXPECT_EQ(again["reference"]["key"], first["reference"]["key"]);
    EXPECT_EQ(again["vs_reference"], first["vs_reference"]);
    // Not keyed: the LOD angle and the render's own spp and seed (the reference is exact).
    for (const char* same : {"--angle 10", "--angle 30 --spp 2", "--angle 30 --seed 9"}) {
        const auto s = render(same);
        EXPECT_TRUE(s["reference"]["reused"].get<bool>()) << same;
        EXPECT_EQ(s["reference"]["key"], first["reference"]["key"]) << same;
    }
    // Keyed: each changes the reference image.
    for (const char* changed :
         {"--angle 30 --size 16x16", "--angle 30 --ao-rays 3", "--angle 30 --ao-length 0.7",
          "--angle 30 --reference-spp 8", "--angle 30 --reference-seed 12345",
          "--angle 30 --mode pt", "--angle 30 --scene torus"}) {
        const auto s = render(changed);
        EXPECT_FALSE(s["reference"]["reused"].get<bool>()) << changed;
        EXPECT_NE(s["reference"]["key"], first["reference"]["key"]) << changed;
    }
}

TEST(ReferenceCommand, CorruptOrTruncatedCachedReferenceIsRebuilt) {
    const fs::path dir = scratch("reference_corrupt");
    const fs::path cache = dir / "cache";
    const CommandRun first = run(reference_render(dir / "r", cache, "--angle 30"), dir, kNoFlip);
    ASSERT_EQ(first.status, 0) << first.err;
    const auto good = stats_of(dir / "r");
    const fs::path file = cache / (good["reference"]["key"].get<std::string>() + ".ref");
    ASSERT_TRUE(fs::exists(file));
    const auto size = fs::file_size(file);
    std::string bytes(size, '\0');
    std::ifstream(file, std::ios::binary).read(bytes.data(), static_cast<std::streamsize>(size));
    std::string flipped = bytes;
    flipped[size / 2] = static_cast<char>(flipped[size / 2] ^ 0x01);
    for (const std::string& damaged : {bytes.substr(0, size / 3), flipped}) {
        std::ofstream(file, std::ios::binary | std::ios::trunc) << damaged;
        const CommandRun r = run(reference_render(dir / "r", cache, "--angle 30"), dir, kNoFlip);
        ASSERT_EQ(r.status, 0) << r.err;
        const auto s = stats_of(dir / "r");
        EXPECT_FALSE(s["reference"]["reused"].get<bool>()) << "a damaged file is not used";
        EXPECT_EQ(s["vs_reference"], good["vs_reference"]) << "rebuilt to the same image";
        EXPECT_EQ(fs::file_size(file), size) << "and stored again whole";
    }
}

TEST(ReferenceCommand, SweepWritesEqualCostRowsPerSpp) {
    const fs::path dir = scratch("reference_sweep");
    const fs::path out = dir / "s";
    const CommandRun r = run(
        "sweep --scenes cornell --modes ao,pt --angles 0,30 --spps 1,4 --size 24x16 --ao-rays 2 "
        "--reference-spp 16 --bias-spp 8 --shadow-cones exact,deeper --cache-dir " +
            (dir / "cache").string() + " --out " + out.string(),
        dir, kNoFlip);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto table = nlohmann::json::parse(std::ifstream(out / "table.json"));
    ASSERT_EQ(table["rows"].size(), 12u);  // ao: 2 spps x 2 angles; pt: the same x 2 cones
    std::set<std::string> keys;
    std::map<std::string, nlohmann::json> pt_exact_errors;  // by spp: shared by both cones
    for (const auto& row : table["rows"]) {
        EXPECT_TRUE(row["spp"] == 1 || row["spp"] == 4);
        EXPECT_EQ(row["reference_spp"], 16);
        EXPECT_EQ(row["lod_bias_spp"], 8);
        EXPECT_TRUE(row["exact_ref_relmse"].is_number());
        EXPECT_TRUE(row["lod_ref_relmse"].is_number());
        EXPECT_TRUE(row["cycles_exact"].is_number()) << "the cost axis of the curves";
        EXPECT_NEAR(row["tan_angle"].get<double>(), row["angle"] == 0 ? 0.0 : 0.57735, 1e-4);
        keys.insert(row["reference_key"].get<std::string>());
        if (row["mode"] == "ao") {
            EXPECT_GT(row["fetches_ao_exact"].get<double>(), 0.0);
            EXPECT_LT(row["fetches_ao_exact"].get<double>(), row["fetches_exact"].get<double>());
            const double miss = row["ao_miss_fraction"].get<double>();
            EXPECT_TRUE(miss >= 0.0 && miss <= 1.0);
            EXPECT_TRUE(row["shadow_cone"].is_null());
        } else {
            EXPECT_TRUE(row["fetches_ao_exact"].is_null());
            EXPECT_TRUE(row["shadow_cone"] == "exact" || row["shadow_cone"] == "deeper");
            const std::string spp = row["spp"].dump();
            const auto exact = nlohmann::json::array(
                {row["fetches_exact"], row["exact_ref_relmse"], row["exact_ref_mean_bias"]});
            if (pt_exact_errors.count(spp)) {
                EXPECT_EQ(pt_exact_errors[spp], exact) << spp;
            }
            pt_exact_errors[spp] = exact;
        }
        if (row["angle"] == 0) {
            EXPECT_EQ(row["exact_ref_relmse"], row["lod_ref_relmse"]);
        }
    }
    EXPECT_EQ(keys.size(), 2u) << "one reference per (scene, mode), shared by every spp";
    EXPECT_TRUE(fs::exists(out / "runs" / "cornell_pt_S4_T30" / "stats.json"));
    const auto deeper = nlohmann::json::parse(
        std::ifstream(out / "runs" / "cornell_pt_S4_T30_deeper" / "stats.json"));
    EXPECT_EQ(deeper["settings"]["shadow_cone"], "deeper");
    EXPECT_GT(deeper["lod"]["by_ray_type"]["shadow"]["proxies"].get<double>(), 0.0);
}

TEST(ReferenceCommand, BadReferenceOptionsExitTwo) {
    const fs::path dir = scratch("reference_bad");
    const std::string out = " --scene single_triangle --size 8x8 --out " + (dir / "r").string();
    const std::string cases[] = {
        "render --bias-spp 8" + out,
        "render --seeds 3" + out,
        "render --reference-spp -1" + out,
        "render --reference-spp 8 --seeds 0" + out,
        "render --reference-spp 8 --seed 7 --reference-seed 7" + out,
        "render --reference-spp 8 --seed 7 --seeds 3 --reference-seed 9" + out,
        "render --shadow-cone wide" + out,
        "sweep --spps 1,0" + out,
        "sweep --spps 1,,4" + out,
        "sweep --spps x" + out,
        "sweep --shadow-cones exact,wide" + out,
    };
    for (const auto& args : cases) {
        const CommandRun r = run(args, dir);
        EXPECT_EQ(r.status, 2) << args;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
        EXPECT_TRUE(leftovers(dir).empty()) << args;
    }
}

}  // namespace
