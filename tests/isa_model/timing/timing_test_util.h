// Helpers shared by the timing model's tests: node pointers, small configurations, streams.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "bvh_node_pointer.h"
#include "bvhsim/timing/simulate.h"

namespace bvhsim::timing::test {

inline uint32_t box32(uint64_t byte_offset) {
    return bvh_make_node_pointer(byte_offset, BVH_NODE_BOX32);
}
inline uint32_t box16(uint64_t byte_offset) {
    return bvh_make_node_pointer(byte_offset, BVH_NODE_BOX16);
}
inline uint32_t triangle(uint64_t byte_offset) {
    return bvh_make_node_pointer(byte_offset, BVH_NODE_TRIANGLE_0);
}

/// The default (RX 6800 XT-like) configuration on a single CU with `slots` resident waves.
inline TimingConfig single_cu(uint64_t slots = 1) {
    TimingConfig config;
    config.compute_units = 1;
    config.waves_per_cu = slots;
    return config;
}

/// Random streams: `rays` rays of 1..max_length instructions over `nodes` 64 B-aligned nodes
/// (box32 at even slots, triangles and box16 at odd slots), so nodes of a wave coincide often.
inline std::vector<std::vector<uint32_t>> random_rays(uint64_t seed, uint64_t rays,
                                                      uint64_t max_length, uint64_t nodes) {
    std::mt19937_64 rng(seed);
    std::vector<std::vector<uint32_t>> out(rays);
    for (auto& ray : out) {
        ray.resize(1 + rng() % max_length);
        for (uint32_t& pointer : ray) {
            const uint64_t slot = rng() % nodes;
            const uint64_t offset = slot * 64;
            if (slot % 2 == 0) {
                pointer = box32(offset);
            } else {
                pointer = rng() % 2 ? triangle(offset) : box16(offset);
            }
        }
    }
    return out;
}

/// The records of wave `wave`, in iteration order.
inline std::vector<WaveInstructionRecord> wave_records(
    const std::vector<WaveInstructionRecord>& all, uint64_t wave) {
    std::vector<WaveInstructionRecord> out;
    for (const auto& record : all) {
        if (record.wave == wave) out.push_back(record);
    }
    return out;
}

}  // namespace bvhsim::timing::test
