// The bad-input corpus : malformed glTF files (the project's own in tests/data/bad_input
// and the malformed ones Debian's assimp-testmodels ships), corrupted traces, invalid
// instruction vectors and impossible options. Each must give a one-line error on stderr and a
// non-zero exit, never a crash (a signal) or a hang, and must leave no output behind.
#include <gtest/gtest.h>

#include <filesystem>

#include "tools/cli_harness.h"

namespace bvhsim::cli {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(BVHSIM_SOURCE_DIR) / "tests/data/bad_input";
const fs::path kAssimp = "/usr/share/assimp/models/glTF2";

// stdout to /dev/null; timeout(1) turns a hang into a failure (status 124).
test::CommandRun run(const std::string& args) {
    return test::run_bvhsim(args, {.timeout_s = 60});
}

// A clean refusal: exit status 1 or 2 (not a signal, not timeout's 124), a message that ends
// in one newline, on one line (libpng may add its own lines first: the last one is ours).
void expect_clean_error(const std::string& args) {
    const test::CommandRun o = run(args);
    ASSERT_TRUE(o.exited) << args;
    EXPECT_TRUE(o.status == 2 || o.status == 1) << args << " exited " << o.status << ": " << o.err;
    ASSERT_FALSE(o.err.empty()) << args;
    EXPECT_EQ(o.err.back(), '\n') << args;
    const std::string last = o.err.substr(o.err.rfind('\n', o.err.size() - 2) + 1);
    EXPECT_NE(last.find("bvhsim"), std::string::npos) << args << ": " << o.err;
    EXPECT_LT(last.size(), 400u) << args;
}

TEST(BadInput, MalformedGltfFilesOfTheProject) {
    for (const char* file :
         {"mesh_out_of_range.gltf", "self_child.gltf", "truncated.glb", "broken_json.gltf"})
        expect_clean_error("bvh --no-embree --scene " + (kData / file).string());
}

TEST(BadInput, MalformedGltfFilesOfAssimpTestmodels) {
    if (!fs::exists(kAssimp))
        GTEST_SKIP() << "assimp-testmodels is not installed (scripts/setup installs it)";
    const char* files[] = {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb",
                           "IndexOutOfRange/IndexOutOfRange.gltf",
                           "MissingBin/BoxTextured.gltf",
                           "RecursiveNodes/RecursiveNodes.gltf",
                           "wrongTypes/badArray.gltf",
                           "wrongTypes/badNumber.gltf",
                           "TestNoRootNode/NoScene.gltf"};
    for (const char* file : files) {
        if (!fs::exists(kAssimp / file)) {
            ADD_FAILURE() << "missing test model " << file;
            continue;
        }
        expect_clean_error("bvh --no-embree --scene " + (kAssimp / file).string());
    }
}

TEST(BadInput, InvalidInstructionVectors) {
    for (const char* file : {"short_children.jsonl", "bad_hex.jsonl", "binary.jsonl"})
        expect_clean_error("isa --in " + (kData / file).string());
}

TEST(BadInput, CorruptedTraces) {
    for (const char* file : {"truncated_header.trace", "bad_magic.trace"}) {
        expect_clean_error("trace info " + (kData / file).string());
        expect_clean_error("trace replay " + (kData / file).string());
    }
    expect_clean_error("trace info /nonexistent.trace");
}

TEST(BadInput, ImpossibleOptions) {
    expect_clean_error("bvh --scene no_such_scene");
    expect_clean_error("traverse --scene cornell --size -4x3");
    expect_clean_error("traverse --scene cornell --size 0x0");
    expect_clean_error("traverse --scene cornell --angle 95");
    expect_clean_error("traverse --scene cornell --angle nan");
    expect_clean_error("traverse --scene cornell --ao-rays 0");
    expect_clean_error("traverse --scene cornell --backend vulkan");
    expect_clean_error("trace record --scene cornell");
    expect_clean_error("trace frobnicate");
    // Node formats (docs/bvh_formats.md).
    expect_clean_error("bvh --no-embree --scene cornell --bvh-format gpurt");
    expect_clean_error("bvh --no-embree --scene cornell --box16 half");
    expect_clean_error("bvh --no-embree --scene cornell --box16-threshold 0.5");
    expect_clean_error("bvh --no-embree --scene cornell --box16-threshold inf");
    expect_clean_error("bvh --no-embree --scene cornell --triangle-pairs maybe");
    expect_clean_error("traverse --scene cornell --bvh-format amd");
    expect_clean_error("sweep --scenes cornell --bvh-formats radv,nope --list-cells");
    expect_clean_error("sweep --scenes cornell --bvh-formats radv,radv --list-cells");
    expect_clean_error("sweep --scenes cornell --bvh-formats amdvlk --box16 all --list-cells");
}

// The ray options are declared and checked once (tools/bvhsim/ray_options.h): every command that
// traces rays refuses the same out-of-range --threads with the same line, before any work.
TEST(BadInput, EveryCommandChecksThreadsTheSameWay) {
    const std::string trace =
        (fs::path(BVHSIM_SOURCE_DIR) / "traces/golden/cornell_ao_t0.trace").string();
    for (const std::string& command : std::vector<std::string>{
             "render --scene cornell", "sweep --scenes cornell --angles 30",
             "timing --scene cornell", "traverse --scene cornell", "visits --scene cornell",
             "trace record --out x.trace", "trace replay " + trace, "visits --trace " + trace}) {
        const test::CommandRun o = run(command + " --threads 5000");
        ASSERT_TRUE(o.exited) << command;
        EXPECT_EQ(o.status, 2) << command << ": " << o.err;
        EXPECT_NE(o.err.find("--threads must be in 0..1024"), std::string::npos)
            << command << ": " << o.err;
    }
}

TEST(BadInput, UnwritableOutputLeavesNothing) {
    expect_clean_error("trace record --scene cornell --size 4x4 --out /nonexistent_dir/x.trace");
    const fs::path dir = test::scratch("bad_input", "", false);
    const fs::path target = dir / "failed.trace";
    fs::remove(target);
    // A trace whose recording fails (an unknown scene) leaves neither the file nor its .partial.
    expect_clean_error("trace record --scene no_such_scene --out " + target.string());
    EXPECT_FALSE(fs::exists(target));
    EXPECT_FALSE(fs::exists(target.string() + ".partial"));
}

}  // namespace
}  // namespace bvhsim::cli
