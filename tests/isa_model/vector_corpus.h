// A corpus of instructions for whole-model properties (LOD off equals baseline) and for the
// cpu/opencl comparison: hard special values in every operand, all node types, random T#.
#pragma once

#include <vector>

#include "bvhsim/isa/instruction.h"

namespace bvhsim::isa::test {

struct IsaCase {
    std::vector<uint32_t> memory;  // 32 words: one box32 node or a triangle/box16 node + padding
    Words4 tsharp{};
    std::vector<uint32_t> vgprs;  // 11, A16 = 0
    BvhLodOperands lod{0, 0, 0u, 0.0f, 0u};
    ModelOptions options;
};

// Deterministic: the same cases every run.
std::vector<IsaCase> instruction_corpus(size_t random_cases = 20000);

}  // namespace bvhsim::isa::test
