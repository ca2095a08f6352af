// The box32 node's tuned paths against its reference form (bvh_intersect_box_reference,
// isa_model/core/bvh_intersect_reference.h), word for word on every result and approx word, on
// random and adversarial nodes and rays: NaN, infinities, signed zeros, denormals, zero
// directions, origins on slab planes, equal keys, empty slots, every box_grow, sort on and off,
// with and without the LOD extension (docs/instruction.md §6, §14). The tuned paths are the
// four-lane one that box32 nodes take (bvh_intersect_box32: bvh_box_test4, bvh_sort_children4
// and the branches for few valid children) and the four-slot one that box16 nodes take
// (bvh_intersect_box: bvh_box_test, bvh_sort_children). Included by box_lanes_test.cpp (the
// build's dispatch: the widest clone the CPU has), box_lanes_portable_test.cpp (the portable
// clone) and one file per x86-64 clone (box_lanes_avx2_test.cpp, box_lanes_avx512_test.cpp),
// each naming its suite BOX_LANES_SUITE.
#pragma once

#include <gtest/gtest.h>

#include <random>

#include "isa_test_util.h"

namespace bvhsim::isa::test {
namespace {

// A value from a pool that mixes ordinary coordinates with the cases that break a careless
// vectorisation (min/max operand order, NaN and signed-zero handling).
class Values {
  public:
    explicit Values(uint32_t seed) : m_random(seed) {}

    float any() {
        static constexpr float kSpecial[] = {
            0.0f,    -0.0f,    kInf, -kInf, kNaN, 1e-40f, -1e-40f, 1.17549435e-38f,
            3.4e38f, -3.4e38f, 1.0f, -1.0f, 0.5f, 2.0f,   -2.0f};
        switch (pick(4)) {
            case 0:
                return kSpecial[pick(sizeof kSpecial / sizeof kSpecial[0])];
            case 1:
                return static_cast<float>(static_cast<int>(pick(9)) - 4);  // lattice: ties
            default:
                return std::uniform_real_distribution<float>(-4.0f, 4.0f)(m_random);
        }
    }
    // Mostly ordinary, sometimes special.
    float mostly_plain() { return pick(8) == 0 ? any() : plain(); }
    float plain() { return std::uniform_real_distribution<float>(-4.0f, 4.0f)(m_random); }
    uint32_t pick(uint32_t n) {
        return std::uniform_int_distribution<uint32_t>(0, n - 1)(m_random);
    }

  private:
    std::mt19937 m_random;
};

struct Case {
    std::vector<uint32_t> memory;
    BvhDescriptor desc;
    BvhRay ray;
    BvhLodOperands lod;
    int lod_enabled;
};

Case random_case(Values& v) {
    Case c;
    BvhBox32Node node{};
    for (int i = 0; i < 4; ++i) {
        node.child[i] = v.pick(5) == 0 ? BVH_INVALID_NODE : 8 * (1 + v.pick(1000)) + 5;
        const int copy = v.pick(4) == 0 && i > 0 ? static_cast<int>(v.pick(i)) : -1;
        for (int a = 0; a < 3; ++a) {
            if (copy >= 0) {  // an equal box: equal keys in the sort
                node.bounds[i][a] = node.bounds[copy][a];
                node.bounds[i][3 + a] = node.bounds[copy][3 + a];
                continue;
            }
            float lo = v.mostly_plain(), hi = v.mostly_plain();
            if (v.pick(6) != 0 && lo > hi) std::swap(lo, hi);  // mostly proper boxes
            node.bounds[i][a] = lo;
            node.bounds[i][3 + a] = hi;
        }
    }
    node.emissive_mask = v.pick(16);
    c.memory.assign(BVH_BOX32_WORDS, 0u);
    std::memcpy(c.memory.data(), &node, sizeof node);
    c.desc = descriptor_for(c.memory);
    c.desc.box_grow = v.pick(3) == 0 ? v.pick(256) : BVH_DESC_BOX_GROW_DEFAULT;
    c.desc.box_sort = v.pick(8) == 0 ? 0u : 1u;
    for (int a = 0; a < 3; ++a) {
        // An origin on a slab plane of some child: (plane - origin) = 0, times inv = inf: NaN.
        c.ray.origin[a] = v.pick(6) == 0 ? node.bounds[v.pick(4)][3 * v.pick(2) + a] : v.any();
        c.ray.dir[a] = v.pick(5) == 0 ? (v.pick(2) ? 0.0f : -0.0f) : v.any();
        c.ray.inv_dir[a] = v.pick(10) == 0 ? v.any() : 1.0f / c.ray.dir[a];
    }
    c.ray.extent = v.pick(4) == 0 ? v.any() : kInf;
    c.lod = {v.pick(3) == 0 ? v.any() : std::abs(v.plain()) * 0.2f,
             v.pick(3) == 0 ? v.any() : std::abs(v.plain()), 0u, 0.0f, 0u};
    c.lod_enabled = static_cast<int>(v.pick(2));
    // Every acceptance policy (docs/lod_policies.md), its option, parameter and random value.
    c.lod.policy = v.pick(4) | (v.pick(2) ? BVH_LOD_POLICY_OPTION : 0u);
    c.lod.param = v.pick(4) == 0 ? v.any() : std::abs(v.plain()) * 0.25f;
    c.lod.random = (v.pick(65536) << 16) | v.pick(65536);
    return c;
}

struct Words {
    uint32_t result[4], approx[4];
};

Words reference_path(const Case& c) {
    const BvhNodeMemory memory{c.memory.data(), c.memory.size(), nullptr, 0};
    Words w;
    bvh_intersect_box_reference(&memory, &c.desc, BVH_NODE_BOX32, &c.ray, &c.lod, c.lod_enabled,
                                w.result, w.approx);
    return w;
}

Words slot_path(const Case& c) {
    const BvhNodeMemory memory{c.memory.data(), c.memory.size(), nullptr, 0};
    Words w;
    bvh_intersect_box(&memory, &c.desc, BVH_NODE_BOX32, &c.ray, &c.lod, c.lod_enabled, w.result,
                      w.approx);
    return w;
}

// A suite for one clone names its target (BOX_LANES_TARGET, the clone's target attribute) and
// the CPU check that it needs (BOX_LANES_HOST_HAS); the path is then inlined into lane_path
// (BVH_INLINE_VECTOR_PATH) and compiled for that target.
#ifndef BOX_LANES_TARGET
#define BOX_LANES_TARGET
#define BOX_LANES_HOST_HAS true
#endif

BOX_LANES_TARGET Words lane_path(const Case& c) {
    const BvhNodeMemory memory{c.memory.data(), c.memory.size(), nullptr, 0};
    Words w;
    bvh_intersect_box32(&memory, &c.desc, BVH_NODE_BOX32, &c.ray, &c.lod, c.lod_enabled, w.result,
                        w.approx);
    return w;
}

TEST(BOX_LANES_SUITE, SameWordsAsTheReferenceOnRandomAndAdversarialNodes_6_and_14) {
    if (!(BOX_LANES_HOST_HAS)) GTEST_SKIP() << "the CPU lacks this clone's extensions";
    Values values(20261215);
    size_t hits = 0, accepted = 0, tied = 0, misses = 0;
    for (int n = 0; n < 400000; ++n) {
        const Case c = random_case(values);
        const Words reference = reference_path(c), lanes = lane_path(c), slots = slot_path(c);
        for (int i = 0; i < 4; ++i) {
            ASSERT_EQ(reference.result[i], lanes.result[i]) << "case " << n << " slot " << i;
            ASSERT_EQ(reference.approx[i], lanes.approx[i]) << "case " << n << " slot " << i;
            ASSERT_EQ(reference.result[i], slots.result[i]) << "case " << n << " slot " << i;
            ASSERT_EQ(reference.approx[i], slots.approx[i]) << "case " << n << " slot " << i;
            hits += reference.result[i] != BVH_INVALID_NODE;
            misses += reference.result[i] == BVH_INVALID_NODE;
            accepted += bvh_approx_accepted(reference.approx[i]);
            tied += i > 0 && reference.result[i] != BVH_INVALID_NODE && c.lod_enabled &&
                    reference.approx[i] >> 3 == reference.approx[i - 1] >> 3;
        }
    }
    // The cases reach every branch of the rules: hits, misses, proxies and equal keys.
    EXPECT_GT(hits, 100000u);
    EXPECT_GT(misses, 100000u);
    EXPECT_GT(accepted, 1000u);
    EXPECT_GT(tied, 1000u);
}

TEST(BOX_LANES_SUITE, OriginInsideEveryChildKeepsTheNetworkOrderOfEqualKeys_6_3) {
    // Four boxes around the origin: every t0 is +0, so the order is the network's on ties.
    const auto memory = box32_node({{{-1, -1, -1}, {1, 1, 1}},
                                    {{-2, -2, -2}, {2, 2, 2}},
                                    {{-3, -3, -3}, {3, 3, 3}},
                                    {{-4, -4, -4}, {4, 4, 4}}});
    if (!(BOX_LANES_HOST_HAS)) GTEST_SKIP() << "the CPU lacks this clone's extensions";
    Case c{memory, descriptor_for(memory), make_ray({0, 0, 0}, {1, 2, 3}), {0, 0, 0u, 0.0f, 0u}, 0};
    const Words reference = reference_path(c), lanes = lane_path(c);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(reference.result[i], lanes.result[i]) << i;
    EXPECT_NE(lanes.result[3], BVH_INVALID_NODE);
}

}  // namespace
}  // namespace bvhsim::isa::test
