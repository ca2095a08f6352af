// Builders for instruction-level tests: nodes, rays, and one-call evaluation. Every evaluation
// through run() and run_lod() also checks that the instruction the backends run (bvh_intersect)
// gives the words of its reference form (bvh_intersect_reference), so each rule's test covers
// both forms.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "bvhsim/isa/instruction.h"

namespace bvhsim::isa::test {

inline constexpr float kInf = std::numeric_limits<float>::infinity();
inline constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

struct Box {
    std::array<float, 3> min, max;
};

// A box32 node at byte 0 with the given children (missing ones: INVALID with NaN boxes).
inline std::vector<uint32_t> box32_node(const std::vector<Box>& boxes,
                                        std::array<uint32_t, 4> children = {13, 21, 29, 37},
                                        uint32_t emissive_mask = 0) {
    BvhBox32Node node{};
    for (int i = 0; i < 4; ++i) {
        if (i < static_cast<int>(boxes.size())) {
            node.child[i] = children[i];
            for (int a = 0; a < 3; ++a) {
                node.bounds[i][a] = boxes[i].min[a];
                node.bounds[i][3 + a] = boxes[i].max[a];
            }
        } else {
            node.child[i] = BVH_INVALID_NODE;
            for (float& bound : node.bounds[i]) bound = kNaN;
        }
    }
    node.emissive_mask = emissive_mask;
    std::vector<uint32_t> words(BVH_BOX32_WORDS);
    std::memcpy(words.data(), &node, sizeof node);
    return words;
}

inline std::vector<uint32_t> triangle_node(std::array<float, 3> a, std::array<float, 3> b,
                                           std::array<float, 3> c,
                                           uint32_t id = BVH_TRIANGLE_ID_IDENTITY) {
    BvhTriangleNode node{};
    for (int k = 0; k < 3; ++k) {
        node.v[0][k] = a[k];
        node.v[1][k] = b[k];
        node.v[2][k] = c[k];
    }
    node.triangle_id = id;
    std::vector<uint32_t> words(BVH_TRIANGLE_WORDS);
    std::memcpy(words.data(), &node, sizeof node);
    return words;
}

// A ray with inv_dir = 1 / dir, as gpurt and RADV pass it (§6.2).
inline BvhRay make_ray(std::array<float, 3> origin, std::array<float, 3> dir, float extent = kInf) {
    BvhRay ray{};
    for (int a = 0; a < 3; ++a) {
        ray.origin[a] = origin[a];
        ray.dir[a] = dir[a];
        ray.inv_dir[a] = 1.0f / dir[a];
    }
    ray.extent = extent;
    return ray;
}

inline BvhDescriptor descriptor_for(const std::vector<uint32_t>& memory) {
    return bvh_descriptor_default(memory.size() / 16 - 1);
}

// The words of the instruction's reference form (isa_model/core/bvh_intersect_reference.h);
// `lod` null: the baseline instruction.
inline InstructionResult run_reference(const std::vector<uint32_t>& memory, uint32_t node_pointer,
                                       const BvhRay& ray, const BvhDescriptor& desc,
                                       const BvhLodOperands* lod = nullptr,
                                       const ModelOptions& options = {}) {
    const BvhNodeMemory node_memory{memory.data(), memory.size(), nullptr, 0};
    const BvhLodOperands no_lod{0.0f, 0.0f, 0u, 0.0f, 0u};
    InstructionResult out;
    bvh_intersect_reference(&node_memory, &desc, node_pointer, &ray, lod ? lod : &no_lod,
                            lod != nullptr, options.core_flags(), out.result.data(),
                            out.approx.data());
    return out;
}

inline InstructionResult run(const std::vector<uint32_t>& memory, uint32_t node_pointer,
                             const BvhRay& ray, const BvhDescriptor* desc = nullptr,
                             const ModelOptions& options = {}) {
    const BvhDescriptor d = desc ? *desc : descriptor_for(memory);
    const InstructionResult out = image_bvh_intersect_ray(memory, d, {node_pointer, ray}, options);
    EXPECT_EQ(out, run_reference(memory, node_pointer, ray, d, nullptr, options))
        << "the instruction and its reference form disagree";
    return out;
}

inline InstructionResult run_lod(const std::vector<uint32_t>& memory, uint32_t node_pointer,
                                 const BvhRay& ray, float lod_tan, float lod_width,
                                 const BvhDescriptor* desc = nullptr,
                                 const ModelOptions& options = {}) {
    const BvhDescriptor d = desc ? *desc : descriptor_for(memory);
    const BvhLodOperands lod{lod_tan, lod_width, 0u, 0.0f, 0u};
    const InstructionResult out =
        image_bvh_intersect_ray_lod(memory, d, {node_pointer, ray}, lod, options);
    EXPECT_EQ(out, run_reference(memory, node_pointer, ray, d, &lod, options))
        << "the extended instruction and its reference form disagree";
    return out;
}

inline float f32(uint32_t bits) {
    return bvh_as_f32(bits);
}
inline uint32_t bits(float value) {
    return bvh_as_u32(value);
}

}  // namespace bvhsim::isa::test
