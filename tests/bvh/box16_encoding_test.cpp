// Tests of the fp16 box rounding (bvh/src/box16_encoding.cpp, docs/bvh_formats.md): every
// decoded box contains its fp32 box, the rounding is the tightest such, and the encoder's box16
// nodes decode through the instruction model's own bvh_load_child_boxes to the same boxes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "bvh_intersect.h"
#include "bvhsim/bvh/box16_encoding.h"
#include "bvhsim/bvh/build_bvh.h"
#include "bvhsim/bvh/bvh_validator.h"
#include "bvhsim/scene/scene_source.h"

namespace bvhsim::bvh {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

std::vector<float> hard_coordinates() {
    std::vector<float> values = {0.0f,     -0.0f,    1.0f,     -1.0f,    0.1f,       -0.1f,
                                 1.0f / 3, 65504.0f, 65505.0f, 65519.0f, 65520.0f,   70000.0f,
                                 1e30f,    -1e30f,   kInf,     -kInf,    6.1035e-5f, 6.0e-5f,
                                 1e-7f,    -1e-7f,   1e-10f,   -1e-10f,  1e-40f,     -1e-40f,
                                 2049.0f,  -2049.0f, 123.456f, -7.77e3f};
    for (float v : {65504.0f, 2.0f, 6.103515625e-05f, 5.9604645e-08f}) {
        values.push_back(std::nextafter(v, kInf));
        values.push_back(std::nextafter(v, -kInf));
        values.push_back(-std::nextafter(v, kInf));
    }
    return values;
}

TEST(Box16Rounding, DownIsTheLargestHalfNotAboveAndUpTheSmallestNotBelow) {
    for (float x : hard_coordinates()) {
        const float down = bvh_half_to_f32(half_round_down(x));
        const float up = bvh_half_to_f32(half_round_up(x));
        EXPECT_LE(down, x) << x;
        EXPECT_GE(up, x) << x;
        // Tight: the next half outward-adjacent on the other side crosses x.
        const std::uint16_t d = half_round_down(x), u = half_round_up(x);
        if (down == x) EXPECT_EQ(up, x) << x;
        if (std::isfinite(down) && down != x && !std::signbit(down) && d != 0x7bffu)
            EXPECT_GT(bvh_half_to_f32(static_cast<std::uint16_t>(d + 1)), x) << x;
        if (std::isfinite(up) && up != x && std::signbit(up) && u != 0xfbffu)
            EXPECT_LT(bvh_half_to_f32(static_cast<std::uint16_t>(u + 1)), x) << x;
    }
}

TEST(Box16Rounding, OutOfRangeBecomesInfinityOnlyOutward) {
    EXPECT_EQ(bvh_half_to_f32(half_round_up(70000.0f)), kInf);
    EXPECT_EQ(bvh_half_to_f32(half_round_down(70000.0f)), 65504.0f);
    EXPECT_EQ(bvh_half_to_f32(half_round_down(-70000.0f)), -kInf);
    EXPECT_EQ(bvh_half_to_f32(half_round_up(-70000.0f)), -65504.0f);
    EXPECT_EQ(bvh_half_to_f32(half_round_up(1e-10f)), 5.9604645e-08f);  // smallest subnormal
    EXPECT_EQ(bvh_half_to_f32(half_round_down(1e-10f)), 0.0f);
    EXPECT_TRUE(std::isnan(bvh_half_to_f32(half_round_up(std::nanf("")))));
}

TEST(Box16Rounding, EveryHalfRoundTripsExactly) {
    for (std::uint32_t h = 0; h < 0x10000u; ++h) {
        const float value = bvh_half_to_f32(h);
        if (std::isnan(value)) continue;
        EXPECT_EQ(bvh_half_to_f32(half_round_down(value)), value) << h;
        EXPECT_EQ(bvh_half_to_f32(half_round_up(value)), value) << h;
    }
}

TEST(Box16Rounding, DecodedBoxesContainTheirFp32Boxes) {
    const std::vector<float> values = hard_coordinates();
    for (float lo : values) {
        for (float hi : values) {
            if (!(lo <= hi)) continue;
            Aabb box;
            box.lo = glm::vec3(lo, -hi, lo);
            box.hi = glm::vec3(hi, -lo, hi);
            const Aabb decoded = widen_half_box(round_box_outward(box));
            for (int a = 0; a < 3; ++a) {
                EXPECT_LE(decoded.lo[a], box.lo[a]) << lo << " " << hi;
                EXPECT_GE(decoded.hi[a], box.hi[a]) << lo << " " << hi;
            }
        }
    }
}

// The encoder's box16 nodes, read by the instruction model, give the rounded child boxes, and
// those contain the boxes the children are built from (checked through the validator too).
TEST(Box16Nodes, InstructionDecodeIsTheEncodersRounding) {
    const scene::Scene scene = scene::load_scene("cornell");
    BuildConfig config;
    config.format.box16 = Box16Mode::kAll;
    const BvhImage image = build_bvh(scene, config).image;
    const BvhNodeMemory memory{image.words.data(), image.words.size(), nullptr, 0};
    std::size_t box16_nodes = 0;
    std::vector<std::uint32_t> stack = {BVH_NODE_BOX32};
    while (!stack.empty()) {
        const std::uint32_t node = stack.back();
        stack.pop_back();
        const std::uint64_t w = bvh_node_byte_offset(node) / 4;
        BvhBoxBounds decoded;
        bvh_load_child_boxes(&memory, w, bvh_node_type(node), &decoded);
        for (int i = 0; i < 4; ++i) {
            const std::uint32_t child = image.words[w + i];
            if (child == BVH_INVALID_NODE) continue;
            if (bvh_is_box_type(bvh_node_type(child))) stack.push_back(child);
            if (bvh_node_type(node) != BVH_NODE_BOX16) continue;
            // Halves straight from the words, rounded by hand.
            for (int k = 0; k < 6; ++k) {
                const std::uint32_t word = image.words[w + BVH_BOX16_BOUNDS_WORD + 3 * i + k / 2];
                const float half = bvh_half_to_f32((word >> (16 * (k % 2))) & 0xffffu);
                const float model = k < 3 ? decoded.min[k][i] : decoded.max[k - 3][i];
                EXPECT_EQ(std::memcmp(&half, &model, 4), 0);
            }
        }
        box16_nodes += bvh_node_type(node) == BVH_NODE_BOX16;
    }
    EXPECT_GT(box16_nodes, 0u);
    check_node_image(image, &scene);
}

}  // namespace
}  // namespace bvhsim::bvh
