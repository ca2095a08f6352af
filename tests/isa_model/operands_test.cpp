// Node pointers (docs/instruction.md §4), the T# bit positions (§3) and the VGPR operand
// layouts (§2).
#include <gtest/gtest.h>

#include "bvhsim/isa/half.h"
#include "isa_test_util.h"

namespace bvhsim::isa::test {
namespace {

TEST(NodePointer, EncodesByteOffsetAndType_4_1) {
    EXPECT_EQ(bvh_make_node_pointer(0, BVH_NODE_BOX32), 5u);
    EXPECT_EQ(bvh_make_node_pointer(128, BVH_NODE_TRIANGLE_0), 16u);
    EXPECT_EQ(bvh_node_byte_offset(0x0000000du), 64u) << "(ptr & ~7) << 3";
    EXPECT_EQ(bvh_node_type(0x0000000du), 5u);
    EXPECT_EQ(bvh_node_index(0x0000000du), 1u);
    EXPECT_EQ(bvh_node_byte_offset(0xfffffff8u), (uint64_t{0x1fffffff}) * 64) << "32 GiB reach";
}

TEST(Descriptor, FieldsSitAtTheirAbsoluteBits_3) {
    BvhDescriptor desc{};
    desc.box_sort = 1;
    EXPECT_EQ(encode_descriptor(desc), (Words4{0, 1u << 31, 0, 0})) << "box_sort_en is bit 63";
    desc = {};
    desc.box_grow = 0xff;
    EXPECT_EQ(encode_descriptor(desc), (Words4{0, 0xffu << 23, 0, 0})) << "box_grow is bits 62:55";
    desc = {};
    desc.size = (uint64_t{1} << 42) - 1;
    EXPECT_EQ(encode_descriptor(desc), (Words4{0, 0, 0xffffffffu, 0x3ffu}))
        << "size is bits 105:64";
    desc = {};
    desc.triangle_return_mode = 1;
    EXPECT_EQ(encode_descriptor(desc), (Words4{0, 0, 0, 1u << 24}))
        << "triangle_return_mode is bit 120";
    desc = {};
    desc.type = 8;
    EXPECT_EQ(encode_descriptor(desc), (Words4{0, 0, 0, 0x80000000u})) << "type is bits 127:124";
    desc = {};
    desc.base_address = 0xab12345678ull;
    EXPECT_EQ(encode_descriptor(desc), (Words4{0x12345678u, 0xabu, 0, 0})) << "base is bits 39:0";
}

TEST(Descriptor, DecodesRadvDescriptor_3) {
    // RADV's create_bvh_descriptor: d1 = 1 << 31, size 2^42 - 1, IJ mode, type 8.
    const BvhDescriptor desc =
        decode_descriptor({0, 1u << 31, 0xffffffffu, 0x3ffu | (1u << 24) | (8u << 28)});
    EXPECT_EQ(desc.box_sort, 1u);
    EXPECT_EQ(desc.box_grow, 0u);
    EXPECT_EQ(desc.size, (uint64_t{1} << 42) - 1);
    EXPECT_EQ(desc.triangle_return_mode, 1u);
    EXPECT_EQ(desc.type, 8u);
    const BvhDescriptor amd = bvh_descriptor_default(99);
    EXPECT_EQ(decode_descriptor(encode_descriptor(amd)).box_grow, 6u);
    EXPECT_EQ(encode_descriptor(decode_descriptor(encode_descriptor(amd))), encode_descriptor(amd));
}

TEST(Operands, ElevenVgprsInOrder_2_1) {
    const std::vector<uint32_t> vgprs = {0x15,        bits(7.0f), bits(1.0f),    bits(2.0f),
                                         bits(3.0f),  bits(4.0f), bits(5.0f),    bits(6.0f),
                                         bits(0.25f), bits(0.2f), bits(1.0f / 6)};
    const RayOperands op = decode_vgprs(vgprs, false);
    EXPECT_EQ(op.node_pointer, 0x15u);
    EXPECT_EQ(op.ray.extent, 7.0f);
    EXPECT_EQ(op.ray.origin[2], 3.0f);
    EXPECT_EQ(op.ray.dir[0], 4.0f);
    EXPECT_EQ(op.ray.inv_dir[2], 1.0f / 6);
    EXPECT_THROW(decode_vgprs(std::vector<uint32_t>(10), false), std::invalid_argument);
}

TEST(Operands, Rdna2A16PackingIsDense_2_2) {
    // VADDR5 = {dir.x lo, dir.y hi}, VADDR6 = {dir.z lo, inv.x hi}, VADDR7 = {inv.y lo, inv.z hi}.
    auto h = [](float f) {
        return static_cast<uint32_t>(float_to_half(f, HalfRounding::kNearestEven));
    };
    const std::vector<uint32_t> vgprs = {5,
                                         bits(9.0f),
                                         bits(1.0f),
                                         bits(2.0f),
                                         bits(3.0f),
                                         h(0.5f) | (h(-1.0f) << 16),
                                         h(2.0f) | (h(2.0f) << 16),
                                         h(-1.0f) | (h(0.5f) << 16)};
    const RayOperands op = decode_vgprs(vgprs, true);
    EXPECT_EQ(op.ray.dir[0], 0.5f);
    EXPECT_EQ(op.ray.dir[1], -1.0f);
    EXPECT_EQ(op.ray.dir[2], 2.0f);
    EXPECT_EQ(op.ray.inv_dir[0], 2.0f);
    EXPECT_EQ(op.ray.inv_dir[1], -1.0f);
    EXPECT_EQ(op.ray.inv_dir[2], 0.5f);
    EXPECT_EQ(op.ray.extent, 9.0f);
    EXPECT_THROW(decode_vgprs(std::vector<uint32_t>(11), true), std::invalid_argument);
}

TEST(Operands, Bvh64PointerFormMatchesThe32BitFormBelow4G_4_2) {
    const auto memory = box32_node({{{1, 0, 0}, {2, 1, 1}}});
    const BvhRay ray = make_ray({0, 0.5f, 0.5f}, {1, 0, 0});
    EXPECT_EQ(image_bvh64_intersect_ray(memory, descriptor_for(memory), 5, ray),
              run(memory, 5, ray));
    EXPECT_EQ(
        image_bvh64_intersect_ray(memory, descriptor_for(memory), (uint64_t{1} << 32) | 5, ray)
            .result[0],
        BVH_INVALID_NODE);
}

TEST(Half, EveryHalfRoundTripsExactly) {
    for (uint32_t h = 0; h < 0x10000; ++h) {
        if ((h & 0x7c00) == 0x7c00 && (h & 0x3ff)) continue;  // NaN payloads
        const float f = half_to_float(static_cast<uint16_t>(h));
        for (auto mode : {HalfRounding::kNearestEven, HalfRounding::kDown, HalfRounding::kUp})
            ASSERT_EQ(float_to_half(f, mode), h) << std::hex << h;
    }
}

TEST(Half, DirectedRoundingBracketsTheValue) {
    for (float f : {0.1f, -0.1f, 1e-6f, -3e-8f, 65519.0f, 70000.0f, -70000.0f, 3.14159f}) {
        const float down = half_to_float(float_to_half(f, HalfRounding::kDown));
        const float up = half_to_float(float_to_half(f, HalfRounding::kUp));
        EXPECT_LE(down, f);
        EXPECT_GE(up, f);
        EXPECT_LT(down, up);
    }
    EXPECT_EQ(float_to_half(70000.0f, HalfRounding::kNearestEven), 0x7c00)
        << "overflow rounds to inf";
    EXPECT_EQ(float_to_half(65519.0f, HalfRounding::kNearestEven), 0x7bff)
        << "below 65520 stays finite";
    EXPECT_EQ(float_to_half(1.0f + 0x1p-11f, HalfRounding::kNearestEven), 0x3c00) << "tie to even";
    EXPECT_EQ(float_to_half(1.0f + 3 * 0x1p-11f, HalfRounding::kNearestEven), 0x3c02)
        << "tie to even";
}

}  // namespace
}  // namespace bvhsim::isa::test
