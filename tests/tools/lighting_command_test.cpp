// `bvhsim render` and `bvhsim sweep` on glTF files as their authors lit them: a file without
// lights renders under the default sky with exactly one warning, or is refused with one line
// when --environment none leaves it black (render and sweep alike); a file with
// KHR_lights_punctual lights uses them and no sky; the environment is part of a cell's key.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tools/cli_harness.h"

#include "scene/gltf_test_files.h"

namespace {

namespace fs = std::filesystem;

using bvhsim::test::CommandRun;
using bvhsim::test::slurp;

// No FLIP (its script is not found): the tests read stats.json, and FLIP's skip warning goes
// into stats.json only (with --json nothing else reaches stderr).
CommandRun run(const std::string& args, const fs::path& dir) {
    return bvhsim::test::run_bvhsim(
        args, {.dir = dir, .env = "BVHSIM_FLIP_SCRIPT=/nonexistent/flip_mean.py"});
}

int lines(const std::string& text) {
    int count = 0;
    for (char c : text) count += c == '\n';
    return count;
}

// The loader tests' one triangle in z = 0, its front towards +Z, and (optionally) a point
// light one unit in front of it.
fs::path write_triangle(const fs::path& dir, bool with_light) {
    std::string file = bvhsim::test::one_triangle_gltf(
        R"("mesh": 0)",
        with_light
            ? R"(, {"translation": [0.3, 0.3, 1], "extensions": {"KHR_lights_punctual": {"light": 0}}})"
            : "",
        with_light ? "[0, 1]" : "[0]");
    if (with_light)
        file.replace(
            0, 1,
            R"({"extensions": {"KHR_lights_punctual": {"lights": [{"type": "point", "intensity": 5}]}}, )");
    const fs::path path = dir / (with_light ? "lit.gltf" : "unlit.gltf");
    bvhsim::test::write_file(path, file);
    return path;
}

const std::string kSmall = " --mode pt --spp 1 --size 16x9 --no-timing --json";

TEST(LightingCommand, AnUnlitFileRendersUnderTheDefaultSkyWithOneWarning) {
    const fs::path dir = bvhsim::test::scratch_dir("lighting_default_sky");
    const fs::path out = dir / "r";
    const CommandRun r = run(
        "render --scene " + write_triangle(dir, false).string() + kSmall + " --out " + out.string(),
        dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("default sky"), std::string::npos) << r.err;
    const auto stats = nlohmann::json::parse(std::ifstream(out / "stats.json"));
    EXPECT_EQ(stats["settings"]["environment"], "uniform");
    EXPECT_EQ(stats["settings"]["environment_radiance"], nlohmann::json::parse("[1.0, 1.0, 1.0]"));
    EXPECT_EQ(stats["settings"]["default_sky"], true);
    EXPECT_TRUE(stats["error"]["relmse"].is_number());
}

TEST(LightingCommand, ABlackImageIsRefusedWithOneLine) {
    const fs::path dir = bvhsim::test::scratch_dir("lighting_black");
    const fs::path out = dir / "r";
    const std::string scene = write_triangle(dir, false).string();
    const CommandRun r =
        run("render --scene " + scene + kSmall + " --environment none --out " + out.string(), dir);
    EXPECT_NE(r.status, 0);
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("the scene has no light that reaches the camera"), std::string::npos)
        << r.err;
    EXPECT_EQ(r.out, "");  // no relMSE or bias numbers
    EXPECT_FALSE(fs::exists(out));
    // The sweep: the cell errors, naming itself, and no table is written.
    const fs::path table = dir / "sweep";
    const CommandRun s = run("sweep --scenes " + scene +
                                 " --modes pt --angles 30 --spp 1 --size 16x9 --no-timing "
                                 "--environment none --out " +
                                 table.string(),
                             dir);
    EXPECT_NE(s.status, 0);
    EXPECT_NE(s.err.find("no light that reaches the camera"), std::string::npos) << s.err;
    EXPECT_NE(s.err.find("cell unlit_pt_T30"), std::string::npos) << s.err;
    EXPECT_FALSE(fs::exists(table / "table.csv"));
}

TEST(LightingCommand, AFileWithPunctualLightsUsesThemAndNoSky) {
    const fs::path dir = bvhsim::test::scratch_dir("lighting_punctual");
    const fs::path out = dir / "r";
    const CommandRun r = run(
        "render --scene " + write_triangle(dir, true).string() + kSmall + " --out " + out.string(),
        dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const auto stats = nlohmann::json::parse(std::ifstream(out / "stats.json"));
    EXPECT_EQ(stats["settings"]["environment"], "none");
    EXPECT_EQ(stats["settings"]["default_sky"], false);
    EXPECT_GT(stats["exact"]["by_ray_type"]["shadow"]["rays"].get<long long>(), 0);
    EXPECT_EQ(stats["lights"]["punctual"], 1);
    EXPECT_EQ(stats["lights"]["emissive_triangles"], 0);
}

TEST(LightingCommand, BadEnvironmentExitsTwoWithOneLine) {
    const fs::path dir = bvhsim::test::scratch_dir("lighting_bad");
    const CommandRun r = run("render --scene cornell --mode pt --environment uniform:1,x,1 --out " +
                                 (dir / "r").string(),
                             dir);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("--environment"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "r"));
}

TEST(LightingCommand, TheEnvironmentIsInTheCellKey) {
    const fs::path dir = bvhsim::test::scratch_dir("lighting_keys");
    const std::string grid =
        "sweep --scenes " + write_triangle(dir, false).string() +
        " --modes pt --angles 30 --size 16x9 --no-timing --list-cells --environment ";
    const CommandRun a = run(grid + "uniform:1,1,1", dir);
    const CommandRun b = run(grid + "uniform:2,2,2", dir);
    const CommandRun c = run(grid + "auto", dir);
    ASSERT_EQ(a.status, 0) << a.err;
    const auto key = [](const std::string& line) {
        return nlohmann::json::parse(line.substr(0, line.find('\n')))["key"].get<std::string>();
    };
    EXPECT_NE(key(a.out), key(b.out));
    EXPECT_NE(key(b.out), key(c.out));
    const auto cell = nlohmann::json::parse(c.out.substr(0, c.out.find('\n')));
    EXPECT_EQ(cell["settings"]["environment"], "uniform");  // auto resolved for the scene
    EXPECT_EQ(cell["settings"]["default_sky"], true);
}

}  // namespace
