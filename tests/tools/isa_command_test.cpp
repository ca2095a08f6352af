// `bvhsim isa` (docs/cli.md): the line parser, and the executable end to end.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "bvhsim/isa_vector_json.h"
#include "tools/cli_harness.h"

namespace bvhsim::cli {
namespace {

using test::CommandRun;

// Runs bvhsim with `args`, feeding `input` on stdin.
CommandRun run_bvhsim(const std::string& args, const std::string& input = "") {
    return test::run_bvhsim(args, {.input = input});
}

TEST(IsaVectorJson, ParsesNumbersAndBitPatterns) {
    const IsaVector v = parse_isa_vector(
        R"({"node_ptr": 5, "node": {"type": "box32", "children": [13, "0xffffffff", 1, 2],
            "min": [[0,0,0],[0,0,0],[0,0,0],[0,0,0]], "max": [[1,1,1],[1,1,1],[1,1,1],[1,1,1]]},
            "ray": {"origin": [0.1, "0x7fc00000", "-inf"], "dir": [1, 2, 4], "extent": 10},
            "desc": {"box_grow": 0, "box_sort": 0}})");
    EXPECT_EQ(bvh_as_u32(v.operands.ray.origin[0]), 0x3dcccccdu)
        << "0.1 read as the nearest binary32";
    EXPECT_EQ(bvh_as_u32(v.operands.ray.origin[1]), 0x7fc00000u);
    EXPECT_EQ(v.operands.ray.origin[2], -INFINITY);
    EXPECT_EQ(v.operands.ray.inv_dir[2], 0.25f) << "inv_dir defaults to 1/dir";
    EXPECT_EQ(v.memory[1], 0xffffffffu);
    EXPECT_EQ(v.descriptor.box_grow, 0u);
    EXPECT_EQ(v.descriptor.box_sort, 0u);
    EXPECT_EQ(v.descriptor.size, 1u) << "a box32 node spans two 64-byte slots";
    EXPECT_FALSE(v.lod.has_value());
}

TEST(IsaVectorJson, RejectsMalformedLinesWithAReason) {
    const char* bad[] = {
        "{",
        R"({"node_ptr": 5})",
        R"({"node_ptr": 5, "node": {"type": "box64"}, "ray": {}})",
        R"({"node_ptr": -1, "node": {"type": "triangle", "v": [[0,0,0],[1,0,0],[0,1,0]]}, "ray": {"origin": [0,0,0], "dir": [0,0,1], "extent": 1}})",
        R"({"node_ptr": 0, "node": {"type": "triangle", "v": [[0,0,0],[1,0,0]]}, "ray": {"origin": [0,0,0], "dir": [0,0,1], "extent": 1}})",
        R"({"node_ptr": 0, "node": {"type": "triangle", "v": [[0,0,0],[1,0,0],[0,1,0]]}, "ray": {"origin": [0,0], "dir": [0,0,1], "extent": 1}})",
        R"({"node_ptr": 0, "node": {"type": "triangle", "v": [[0,0,0],[1,0,0],[0,1,0]]}, "ray": {"origin": [0,0,0], "dir": [0,0,1], "extent": "0xZZ"}})",
        R"({"node_ptr": 0, "node": {"type": "triangle", "v": [[0,0,0],[1,0,0],[0,1,0]]}, "ray": {"origin": [0,0,0], "dir": [0,0,1], "extent": 1}, "desc": {"box_grow": 256}})",
        R"({"node_ptr": 0, "node": {"type": "triangle", "v": [[0,0,0],[1,0,0],[0,1,0]]}, "ray": {"origin": [0,0,0], "dir": [0,0,1], "extent": 1}, "lod": {"tan": 1}})",
        R"({"node_ptr": 0, "node": {"type": "triangle", "v": [[0,0,0],[1,0,0],[0,1,0]]}, "ray": {"origin": [0,0,0], "dir": [0,0,1], "extent": 1}, "extra": 1})",
        R"([1, 2, 3])",
    };
    for (const char* line : bad)
        EXPECT_THROW(parse_isa_vector(line), std::invalid_argument) << line;
}

// Every example vector (box32, box16, triangle, with and without LOD operands) gives, through
// the instruction the backends run, the words of its reference form
// (isa_model/core/bvh_intersect_reference.h).
TEST(IsaVectorJson, ExampleVectorsGiveTheReferenceFormsWords) {
    std::ifstream in(std::string(BVHSIM_SOURCE_DIR) + "/isa_model/examples/vectors.jsonl");
    ASSERT_TRUE(in) << "isa_model/examples/vectors.jsonl";
    std::string line;
    int checked = 0;
    while (std::getline(in, line)) {
        const IsaVector v = parse_isa_vector(line);
        const BvhNodeMemory memory{v.memory.data(), v.memory.size(), nullptr, 0};
        const BvhLodOperands no_lod{0.0f, 0.0f, 0u, 0.0f, 0u};
        isa::InstructionResult reference;
        bvh_intersect_reference(&memory, &v.descriptor, v.operands.node_pointer, &v.operands.ray,
                                v.lod ? &*v.lod : &no_lod, v.lod.has_value(),
                                v.options.core_flags(), reference.result.data(),
                                reference.approx.data());
        EXPECT_EQ(evaluate(v), reference) << line;
        ++checked;
    }
    EXPECT_GE(checked, 9) << "the lines of vectors.jsonl";
}

TEST(IsaCommand, ExampleVectorsGiveTheDocumentedWords) {
    const CommandRun r = run_bvhsim("isa --in " + std::string(BVHSIM_SOURCE_DIR) +
                                    "/isa_model/examples/vectors.jsonl");
    ASSERT_EQ(r.status, 0) << r.err;
    std::istringstream lines(r.out);
    std::string first;
    std::getline(lines, first);
    // A box32 node with four children, a ray through two of them: nearest first.
    EXPECT_EQ(first, R"({"result":["0x00000015","0x0000000d","0xffffffff","0xffffffff"],)"
                     R"("approx":["0x00000000","0x00000000","0x00000000","0x00000000"]})");
    std::string second;
    std::getline(lines, second);
    // With the LOD operands: dist29(1.0) = 0x3f800000 >> 2, axis x, accepted.
    EXPECT_NE(second.find(R"("approx":["0x7f000001","0x80800001")"), std::string::npos) << second;
}

TEST(IsaCommand, BadLinesAreReportedWithLineNumbersAndExitTwo) {
    const std::string good =
        R"({"node_ptr": 0, "node": {"type": "triangle", "v": [[0,0,2],[1,0,2],[0,1,2]]}, "ray": {"origin": [0.25,0.25,0], "dir": [0,0,1], "extent": 10}})";
    const CommandRun r = run_bvhsim("isa --in -", good + "\n\nnot json\n" + good + "\n");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("line 3: not valid JSON"), std::string::npos) << r.err;
    std::istringstream lines(r.out);
    std::string line;
    int answers = 0, errors = 0;
    while (std::getline(lines, line)) {
        ++answers;
        errors += line.find("\"error\"") != std::string::npos;
    }
    EXPECT_EQ(answers, 3) << "one answer per non-blank line";
    EXPECT_EQ(errors, 1);
}

TEST(IsaCommand, UsageErrors) {
    EXPECT_EQ(run_bvhsim("isa").status, 2);
    EXPECT_EQ(run_bvhsim("isa --in /nonexistent/file.jsonl").status, 2);
    EXPECT_EQ(run_bvhsim("isa --frobnicate").status, 2);
    EXPECT_EQ(run_bvhsim("no-such-command").status, 2);
    const CommandRun help = run_bvhsim("isa --help");
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("--in"), std::string::npos);
}

}  // namespace
}  // namespace bvhsim::cli
