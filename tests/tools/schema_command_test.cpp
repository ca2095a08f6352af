// `bvhsim schema` end to end: every stats.json and timing report the commands write conforms
// to the registered shapes (AO and path tracing, with the optional parts), a file that breaks
// its shape is named with the field, a sweep table has exactly the registered columns, and
// docs/schema.json is what the binary writes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tools/cli_harness.h"

namespace {

namespace fs = std::filesystem;

using bvhsim::test::CommandRun;

std::string read(const fs::path& file) {
    return bvhsim::test::slurp(file);
}

fs::path scratch(const std::string& name) {
    return bvhsim::test::scratch("schema_command", name);
}

CommandRun run(const std::string& args, const fs::path& dir) {
    return bvhsim::test::run_bvhsim(args, {.dir = dir});
}

void expect_conforms(const fs::path& file, const fs::path& dir) {
    const CommandRun check = run("schema --check " + file.string(), dir);
    EXPECT_EQ(check.status, 0) << check.err;
}

TEST(SchemaCommand, RenderStatsConformInBothModesWithTheirOptionalParts) {
    const fs::path dir = scratch("render");
    const std::string common =
        "render --scene cornell --size 16x9 --angle 30 --cache-dir " + (dir / "cache").string();
    ASSERT_EQ(run(common + " --mode ao --reference-spp 4 --seeds 2 --sensitivity --out " +
                      (dir / "ao").string(),
                  dir)
                  .status,
              0);
    expect_conforms(dir / "ao" / "stats.json", dir);
    ASSERT_EQ(run(common + " --mode pt --spp 1 --max-bounces 2 --reference-spp 4 --bias-spp 2 " +
                      "--out " + (dir / "pt").string(),
                  dir)
                  .status,
              0);
    expect_conforms(dir / "pt" / "stats.json", dir);
    ASSERT_EQ(run("render --scene cornell --size 16x9 --angle 0 --no-timing --out " +
                      (dir / "plain").string(),
                  dir)
                  .status,
              0);
    expect_conforms(dir / "plain" / "stats.json", dir);
}

TEST(SchemaCommand, TimingReportsConform) {
    const fs::path dir = scratch("timing");
    for (const std::string& angle : {"0", "30 --sensitivity"}) {
        const CommandRun r = run("timing --scene cornell --size 16x9 --json --angle " + angle, dir);
        ASSERT_EQ(r.status, 0) << r.err;
        std::ofstream(dir / "timing.json") << r.out;
        expect_conforms(dir / "timing.json", dir);
    }
}

TEST(SchemaCommand, VisitsReportsConformLiveRenderedAndFromTraces) {
    const fs::path dir = scratch("visits");
    // A live comparison, a path-traced render's batches, one trace alone and a trace with its
    // exact trace: every optional part of visits.json, and why.json.
    const std::string small = " --scene cornell --size 16x9 --angle 30";
    for (const std::string& args :
         {small + " --json", small + " --mode pt --max-bounces 2 --json"}) {
        const CommandRun r = run("visits" + args, dir);
        ASSERT_EQ(r.status, 0) << r.err;
        std::ofstream(dir / "visits.json") << r.out;
        expect_conforms(dir / "visits.json", dir);
    }
    for (const std::string& angle : {"0", "30"})
        ASSERT_EQ(run("trace record --embed-image --scene cornell --size 16x9 --angle " + angle +
                          " --out " + (dir / ("t" + angle + ".trace")).string(),
                      dir)
                      .status,
                  0);
    const std::string trace = (dir / "t30.trace").string();
    const std::string exact = (dir / "t0.trace").string();
    for (const std::string& args : {trace, trace + " --exact-trace " + exact}) {
        const fs::path out = dir / (args == trace ? "one" : "two");
        const CommandRun r =
            run("visits --no-plots --trace " + args + " --out " + out.string(), dir);
        ASSERT_EQ(r.status, 0) << r.err;
        expect_conforms(out / "visits.json", dir);
        expect_conforms(out / "why.json", dir);
    }
}

TEST(SchemaCommand, SweepTablesConformAndListTheRegisteredColumns) {
    const fs::path dir = scratch("sweep");
    // AO and path tracing, with and without a reference: every column nullable or not.
    const CommandRun r =
        run("sweep --scenes cornell --modes ao,pt --angles 0,30 --size 16x9 --spp 1 "
            "--max-bounces 1 --reference-spp 2 --cache-dir " +
                (dir / "cache").string() + " --out " + (dir / "out").string(),
            dir);
    ASSERT_EQ(r.status, 0) << r.err;
    expect_conforms(dir / "out" / "table.json", dir);
    const auto table = nlohmann::ordered_json::parse(read(dir / "out" / "table.json"));
    const auto schema =
        nlohmann::ordered_json::parse(read(fs::path(BVHSIM_SOURCE_DIR) / "docs/schema.json"));
    std::vector<std::string> registered;
    for (const auto& [name, field] : schema["$defs"]["SweepRow"]["properties"].items())
        registered.push_back(name);
    EXPECT_EQ(table["columns"].get<std::vector<std::string>>(), registered);
    std::istringstream csv(read(dir / "out" / "table.csv"));
    std::string header;
    std::getline(csv, header);
    std::string joined;
    for (const auto& name : registered) joined += (joined.empty() ? "" : ",") + name;
    EXPECT_EQ(header, joined) << "the CSV header is the registered columns in order";
}

TEST(SchemaCommand, AFileThatBreaksItsShapeIsNamedWithTheField) {
    const fs::path dir = scratch("broken");
    ASSERT_EQ(run("render --scene cornell --size 8x8 --angle 30 --out " + (dir / "r").string(), dir)
                  .status,
              0);
    auto stats = nlohmann::json::parse(read(dir / "r" / "stats.json"));
    stats["exact"]["rays"] = "many";
    stats["undocumented"] = 1;
    std::ofstream(dir / "r" / "stats.json") << stats.dump();
    const CommandRun check = run("schema --check " + (dir / "r" / "stats.json").string(), dir);
    EXPECT_EQ(check.status, 1);
    EXPECT_NE(check.err.find("exact.rays: expected integer, got string"), std::string::npos)
        << check.err;
    EXPECT_NE(check.err.find("undocumented: not a field of RenderStats"), std::string::npos);
    const CommandRun missing = run("schema --check " + (dir / "none.json").string(), dir);
    EXPECT_EQ(missing.status, 2);
    EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1) << missing.err;
}

TEST(SchemaCommand, TheCommittedSchemaIsWhatTheBinaryWrites) {
    const fs::path dir = scratch("committed");
    const CommandRun r = run("schema", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, read(fs::path(BVHSIM_SOURCE_DIR) / "docs" / "schema.json"))
        << "regenerate it: bvhsim schema --out docs/schema.json";
}

}  // namespace
