// The `bvhsim isa` line format (docs/cli.md): one JSON object per instruction,
// holding the node contents, the ray, the T# fields and optional LOD operands. Floats are JSON
// numbers (read with strtof: correctly rounded to binary32) or strings holding their bits
// ("0x7fc00000"); "inf", "-inf" and "nan" strings are accepted too. u32 fields are numbers or
// hex strings. Unknown keys are errors, so a typo never silently falls back to a default.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bvhsim/isa/instruction.h"

namespace bvhsim::cli {

struct IsaVector {
    std::vector<uint32_t> memory;  // node memory; the node sits at byte 0
    BvhDescriptor descriptor{};
    isa::RayOperands operands;
    std::optional<BvhLodOperands> lod;  // present: image_bvh_intersect_ray_lod
    isa::ModelOptions options;
};

// Parses one line; throws std::invalid_argument with the reason (no line number).
IsaVector parse_isa_vector(std::string_view line);

isa::InstructionResult evaluate(const IsaVector& vector);

// {"result": ["0x........" x4], "approx": [...]}; with `decode`, a "decoded" object that
// reads the words as a shader would (child order and proxies, or t and barycentrics).
std::string format_isa_result(const IsaVector& vector, const isa::InstructionResult& result,
                              bool decode);

// {"error": "..."}, the answer to a line that is not valid.
std::string format_isa_error(const std::string& reason);

}  // namespace bvhsim::cli
