// image_bvh_intersect_ray: the RDNA2 baseline instruction (docs/instruction.md §6-7).
#include "bvhsim/isa/instruction.h"

namespace bvhsim::isa {

InstructionResult image_bvh_intersect_ray(NodeWords memory, const BvhDescriptor& descriptor,
                                          const RayOperands& operands,
                                          const ModelOptions& options) {
    const BvhNodeMemory node_memory{memory.data(), memory.size(), nullptr, 0};
    const BvhLodOperands no_lod{0.0f, 0.0f, 0u, 0.0f, 0u};
    InstructionResult out;
    bvh_intersect(&node_memory, &descriptor, operands.node_pointer, &operands.ray, &no_lod, 0,
                  options.core_flags(), out.result.data(), out.approx.data());
    return out;
}

}  // namespace bvhsim::isa
