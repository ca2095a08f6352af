// image_bvh_intersect_ray_lod: the LOD extension of docs/instruction.md §14 (Ikeda, Kulkarni,
// Harada 2022, Listing 1): result words as the baseline, plus one approx word per slot.
#include "bvhsim/isa/instruction.h"

namespace bvhsim::isa {

InstructionResult image_bvh_intersect_ray_lod(NodeWords memory, const BvhDescriptor& descriptor,
                                              const RayOperands& operands,
                                              const BvhLodOperands& lod,
                                              const ModelOptions& options) {
    const BvhNodeMemory node_memory{memory.data(), memory.size(), nullptr, 0};
    InstructionResult out;
    bvh_intersect(&node_memory, &descriptor, operands.node_pointer, &operands.ray, &lod, 1,
                  options.core_flags(), out.result.data(), out.approx.data());
    return out;
}

}  // namespace bvhsim::isa
