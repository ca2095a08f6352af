// The C++ face of the instruction model: operand and T# decoding over the shared core
// (isa_model/core/), and one entry point per instruction variant (isa_model/src/insns/).
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "bvh_intersect.h"  // isa_model/core/

namespace bvhsim::isa {

using Words4 = std::array<uint32_t, 4>;

// What one instruction returns: four result dwords and, for the LOD variant, four approx
// words in the same (sorted) slot order; approx is all zero for the baseline.
struct InstructionResult {
    Words4 result{};
    Words4 approx{};
    bool operator==(const InstructionResult&) const = default;
};

// Choices the sources leave open, made selectable (isa_model/README.md).
enum class TriangleTest {
    kEmulation,   // gpurt's software emulation (Moller-Trumbore numerators), the default
    kWatertight,  // Woop, Benthin, Wald 2013, same return words
};

struct ModelOptions {
    TriangleTest triangle_test = TriangleTest::kEmulation;
    uint32_t core_flags() const;
};

// The decoded operands of the 32-bit pointer form.
struct RayOperands {
    uint32_t node_pointer = BVH_INVALID_NODE;
    BvhRay ray{};
};

// The 128-bit T# (docs/instruction.md §3).
BvhDescriptor decode_descriptor(const Words4& words);
Words4 encode_descriptor(const BvhDescriptor& descriptor);

// VGPR_A operand decoding (§2.1, §2.2). `vgprs` must hold exactly 11 (A16 = 0) or 8 (A16 = 1,
// RDNA2 dense packing) dwords; otherwise std::invalid_argument.
RayOperands decode_vgprs(std::span<const uint32_t> vgprs, bool a16);

// Node memory: 32-bit words from the T# base. Nodes outside it read as out of bounds.
using NodeWords = std::span<const uint32_t>;

// image_bvh_intersect_ray (isa_model/src/insns/image_bvh_intersect_ray.cpp).
InstructionResult image_bvh_intersect_ray(NodeWords memory, const BvhDescriptor& descriptor,
                                          const RayOperands& operands,
                                          const ModelOptions& options = {});

// image_bvh64_intersect_ray: the 64-bit pointer form (12 or 9 VGPRs). The pointer's node
// index is ptr[63:3]; an index beyond the memory image is out of bounds (all ones).
InstructionResult image_bvh64_intersect_ray(NodeWords memory, const BvhDescriptor& descriptor,
                                            uint64_t node_pointer, const BvhRay& ray,
                                            const ModelOptions& options = {});

// image_bvh_intersect_ray_lod, the extension of docs/instruction.md §14: the baseline operands
// plus lod_tan and lod_width.
InstructionResult image_bvh_intersect_ray_lod(NodeWords memory, const BvhDescriptor& descriptor,
                                              const RayOperands& operands,
                                              const BvhLodOperands& lod,
                                              const ModelOptions& options = {});

}  // namespace bvhsim::isa
