// `bvhsim render` and `bvhsim sweep` end to end: outputs and stable stats keys on a small
// scene, and bad options -> exit 2 with one line on stderr and nothing left behind.
#include <gtest/gtest.h>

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
    EXPECT_EQ(leftovers(dir), std::vector<std::string>{"r"}) << "no staging folder left";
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
    EXPECT_EQ(header.rfind("scene,view,mode,angle,", 0), 0u);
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
