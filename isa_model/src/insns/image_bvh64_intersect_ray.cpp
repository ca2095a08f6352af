// image_bvh64_intersect_ray: the 64-bit node pointer form (docs/instruction.md §4, §8).
// It differs from the 32-bit form only in the pointer's width: node_addr = ptr[63:3] * 8 bytes
// from the T# base, type = ptr[2:0]; the returned child pointers are the stored 32-bit values.
#include "bvhsim/isa/instruction.h"

namespace bvhsim::isa {

InstructionResult image_bvh64_intersect_ray(NodeWords memory, const BvhDescriptor& descriptor,
                                            uint64_t node_pointer, const BvhRay& ray,
                                            const ModelOptions& options) {
    // A pointer whose high half is set addresses at least 32 GiB past the base: beyond any
    // memory image the simulator holds, so it takes the out-of-bounds rule (all ones).
    if ((node_pointer >> 32) != 0) {
        InstructionResult out;
        out.result.fill(BVH_INVALID_NODE);
        return out;
    }
    return image_bvh_intersect_ray(memory, descriptor,
                                   RayOperands{static_cast<uint32_t>(node_pointer), ray}, options);
}

}  // namespace bvhsim::isa
