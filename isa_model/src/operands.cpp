// Operand and descriptor decoding: thin wrappers over the shared core, with size checks.
#include <stdexcept>
#include <string>

#include "bvhsim/isa/instruction.h"

namespace bvhsim::isa {

uint32_t ModelOptions::core_flags() const {
    return triangle_test == TriangleTest::kWatertight ? BVH_OPTION_WATERTIGHT : 0u;
}

BvhDescriptor decode_descriptor(const Words4& words) {
    return bvh_descriptor_decode(words.data());
}

Words4 encode_descriptor(const BvhDescriptor& descriptor) {
    Words4 words{};
    bvh_descriptor_encode(&descriptor, words.data());
    return words;
}

RayOperands decode_vgprs(std::span<const uint32_t> vgprs, bool a16) {
    const size_t expected = a16 ? BVH_VGPRS_A16 : BVH_VGPRS;
    if (vgprs.size() != expected) {
        throw std::invalid_argument("image_bvh_intersect_ray takes " + std::to_string(expected) +
                                    " VGPRs with A16=" + (a16 ? "1" : "0") + ", got " +
                                    std::to_string(vgprs.size()));
    }
    RayOperands operands;
    operands.node_pointer = vgprs[0];
    operands.ray =
        a16 ? bvh_ray_from_vgprs_a16(vgprs.data() + 1) : bvh_ray_from_vgprs(vgprs.data() + 1);
    return operands;
}

}  // namespace bvhsim::isa
