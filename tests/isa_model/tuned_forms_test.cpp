// The tuned forms of the instruction's rules against their reference forms
// (isa_model/core/bvh_*_reference.h), bit for bit on every output word: the whole instruction
// on the instruction corpus and on random box16 nodes, the child-box decode of both box
// formats, and every sort network on every pattern of valid slots and keys
// (docs/instruction.md §5, §6, §7, §14). The box32 lane paths have their own suites, one per
// clone (box_lanes_cases.h).
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "isa_test_util.h"
#include "vector_corpus.h"

namespace bvhsim::isa::test {
namespace {

TEST(TunedForms, InstructionCorpusGivesTheReferenceWords_6_7_14) {
    size_t box32 = 0, box16 = 0, triangles = 0, accepted = 0;
    for (const IsaCase& c : instruction_corpus()) {
        const BvhDescriptor desc = decode_descriptor(c.tsharp);
        const RayOperands op = decode_vgprs(c.vgprs, false);
        const auto base = image_bvh_intersect_ray(c.memory, desc, op, c.options);
        const auto lod = image_bvh_intersect_ray_lod(c.memory, desc, op, c.lod, c.options);
        ASSERT_EQ(base, run_reference(c.memory, op.node_pointer, op.ray, desc, nullptr, c.options));
        ASSERT_EQ(lod, run_reference(c.memory, op.node_pointer, op.ray, desc, &c.lod, c.options));
        const uint32_t type = bvh_node_type(op.node_pointer);
        box32 += type == BVH_NODE_BOX32 && base.result[0] != BVH_INVALID_NODE;
        box16 += type == BVH_NODE_BOX16 && base.result[0] != BVH_INVALID_NODE;
        triangles += bvh_is_triangle_type(type) && base.result[0] != BVH_F32_POS_INF;
        for (uint32_t word : lod.approx) accepted += bvh_approx_accepted(word);
    }
    // The corpus reaches each path with hits, and the extension accepts children (the box
    // tests below and the lane suites give each box path its hundreds of thousands of cases).
    EXPECT_GT(box32, 50u);
    EXPECT_GT(box16, 20u);
    EXPECT_GT(triangles, 100u);
    EXPECT_GT(accepted, 5u);
}

// A half from a pool that mixes ordinary values with the ones a decode gets wrong: zeros of
// both signs, infinities, NaN, subnormals, the largest finite half.
uint32_t random_half(std::mt19937& random) {
    static constexpr uint32_t kSpecial[] = {0x0000, 0x8000, 0x7c00, 0xfc00, 0x7e00, 0xfe01,
                                            0x0001, 0x83ff, 0x03ff, 0x3c00, 0xbc00, 0x7bff};
    std::uniform_int_distribution<uint32_t> pick(0, 15), bits(0, 0xffff);
    const uint32_t choice = pick(random);
    if (choice == 0) return kSpecial[bits(random) % (sizeof kSpecial / sizeof kSpecial[0])];
    if (choice == 1) return bits(random);
    // An ordinary coordinate in (-4, 4): sign, exponent 13..16 (2^-2 .. 2^1), any mantissa.
    return (bits(random) & 0x8000u) | ((13u + bits(random) % 4u) << 10) | (bits(random) & 0x3ffu);
}

// A box16 child's three dwords: mostly a proper box (min <= max on each axis), sometimes not.
void random_box16_child(std::mt19937& random, uint32_t words[3]) {
    uint32_t half[6];  // min.x, min.y, min.z, max.x, max.y, max.z
    for (uint32_t& h : half) h = random_half(random);
    for (int a = 0; a < 3; ++a)
        if (random() % 6 != 0 && bvh_half_to_f32(half[a]) > bvh_half_to_f32(half[3 + a]))
            std::swap(half[a], half[3 + a]);
    for (int k = 0; k < 3; ++k) words[k] = half[2 * k] | half[2 * k + 1] << 16;
}

TEST(TunedForms, Box16NodesGiveTheReferenceWords_5_6_14) {
    std::mt19937 random(20240610);
    std::uniform_real_distribution<float> coordinate(-4.0f, 4.0f);
    std::uniform_int_distribution<uint32_t> pick(0, 7);
    size_t hits = 0, accepted = 0, rejected = 0;
    for (int n = 0; n < 100000; ++n) {
        std::vector<uint32_t> memory(BVH_BOX16_WORDS);
        for (uint32_t i = 0; i < 4; ++i) {
            memory[i] = pick(random) == 0 ? BVH_INVALID_NODE : 8u * (1u + i) + 5u;
            random_box16_child(random, &memory[BVH_BOX16_BOUNDS_WORD + 3 * i]);
        }
        BvhDescriptor desc = descriptor_for(memory);
        desc.box_grow = pick(random) == 0 ? pick(random) * 36u : BVH_DESC_BOX_GROW_DEFAULT;
        desc.box_sort = pick(random) != 0;
        BvhRay ray = make_ray({coordinate(random), coordinate(random), coordinate(random)},
                              {coordinate(random), coordinate(random), coordinate(random)},
                              pick(random) == 0 ? coordinate(random) : kInf);
        if (pick(random) == 0) ray.dir[pick(random) % 3] = 0.0f;
        for (int a = 0; a < 3; ++a) ray.inv_dir[a] = 1.0f / ray.dir[a];
        const BvhLodOperands lod{std::abs(coordinate(random)) * 0.5f,
                                 std::abs(coordinate(random)) * 0.25f, 0u, 0.0f, 0u};
        const auto base = image_bvh_intersect_ray(memory, desc, {BVH_NODE_BOX16, ray});
        const auto extended = image_bvh_intersect_ray_lod(memory, desc, {BVH_NODE_BOX16, ray}, lod);
        ASSERT_EQ(base, run_reference(memory, BVH_NODE_BOX16, ray, desc)) << "case " << n;
        ASSERT_EQ(extended, run_reference(memory, BVH_NODE_BOX16, ray, desc, &lod)) << "case " << n;
        for (int i = 0; i < 4; ++i) {
            const bool hit = base.result[i] != BVH_INVALID_NODE;
            hits += hit;
            accepted += bvh_approx_accepted(extended.approx[i]);
            rejected += hit && !bvh_approx_accepted(extended.approx[i]);
        }
    }
    // Hits, and among them children the LOD test accepts and children it rejects.
    EXPECT_GT(hits, 10000u);
    EXPECT_GT(accepted, 3000u);
    EXPECT_GT(rejected, 5000u);
}

// The bits of every bound: NaN payloads and signed zeros must survive the decode too.
void expect_same_boxes(const BvhBoxBounds& slots, const BvhNodeMemory& memory, uint32_t type,
                       int n) {
    for (uint32_t i = 0; i < 4; ++i) {
        const BvhAabb box = bvh_child_box(&memory, 0, type, i);
        for (uint32_t a = 0; a < 3; ++a) {
            ASSERT_EQ(bits(slots.min[a][i]), bits(box.min[a])) << "case " << n << " child " << i;
            ASSERT_EQ(bits(slots.max[a][i]), bits(box.max[a])) << "case " << n << " child " << i;
        }
    }
}

TEST(TunedForms, ChildBoxDecodeGivesTheReferenceBoxes_5) {
    std::mt19937 random(5);
    for (int n = 0; n < 20000; ++n) {
        std::vector<uint32_t> words(BVH_BOX32_WORDS);
        for (uint32_t& word : words) word = random();  // any bits: NaN, inf, subnormal
        const BvhNodeMemory memory{words.data(), words.size(), nullptr, 0};
        BvhBoxBounds slots;
        bvh_load_child_boxes(&memory, 0, BVH_NODE_BOX32, &slots);
        expect_same_boxes(slots, memory, BVH_NODE_BOX32, n);
        bvh_load_child_boxes(&memory, 0, BVH_NODE_BOX16, &slots);
        expect_same_boxes(slots, memory, BVH_NODE_BOX16, n);
        BvhBoxPlanes planes;
        bvh_load_box32_planes(&memory, 0, &planes);
        for (uint32_t a = 0; a < 3; ++a) {
            float min[4], max[4];
            bvh_f32x4_store(planes.min[a], min);
            bvh_f32x4_store(planes.max[a], max);
            for (uint32_t i = 0; i < 4; ++i) {
                const BvhAabb box = bvh_box32_child_box(&memory, 0, i);
                ASSERT_EQ(bits(min[i]), bits(box.min[a])) << "case " << n << " child " << i;
                ASSERT_EQ(bits(max[i]), bits(box.max[a])) << "case " << n << " child " << i;
            }
        }
    }
}

struct Sorted {
    uint32_t out[4], approx[4];
    bool operator==(const Sorted& other) const {
        return std::memcmp(out, other.out, sizeof out) == 0 &&
               std::memcmp(approx, other.approx, sizeof approx) == 0;
    }
};

// Every validity mask and every assignment of four keys from {+0, 1, 2, +inf} (t0 is never
// NaN and never -0: equal keys, infinite keys of forced misses, INVALID slots with any key).
// The sorted pointers and approx words of the select form, the lane form and, where at most two
// slots are valid, the branches of the box32 path must be the reference network's.
TEST(TunedForms, SortNetworksGiveTheReferenceOrderOnEveryPattern_6) {
    static constexpr float kKeys[] = {0.0f, 1.0f, 2.0f, kInf};
    const uint32_t pointers[BVH_BOX32_WORDS] = {13, 21, 29, 37};
    const BvhNodeMemory memory{pointers, BVH_BOX32_WORDS, nullptr, 0};
    size_t branches = 0;
    for (uint32_t mask = 0; mask < 16; ++mask) {
        for (uint32_t pattern = 0; pattern < 256; ++pattern) {
            Sorted reference{}, slots{}, lanes{}, few{};
            float key[4], slot_key[4];
            for (uint32_t i = 0; i < 4; ++i) {
                const bool valid = (mask >> i) & 1u;
                reference.out[i] = valid ? pointers[i] : BVH_INVALID_NODE;
                reference.approx[i] = valid ? 0x100u + i : 0u;  // 0 beside INVALID, as issued
                key[i] = kKeys[(pattern >> (2 * i)) & 3u];
            }
            slots = reference;
            std::memcpy(slot_key, key, sizeof key);
            bvh_u32x4 out4 = bvh_u32x4_load(reference.out, 0);
            bvh_u32x4 approx4 = bvh_u32x4_load(reference.approx, 0);
            bvh_f32x4 key4;
            std::memcpy(&key4, key, sizeof key);
            const bvh_i32 took_branches =
                bvh_take_few_children(&memory, 0, out4, key4, approx4, few.out, few.approx);
            bvh_sort_children4(&out4, &key4, &approx4, 1);
            bvh_u32x4_store(out4, lanes.out);
            bvh_u32x4_store(approx4, lanes.approx);
            bvh_sort_children(slots.out, slot_key, slots.approx);
            bvh_sort_children_reference(reference.out, key, reference.approx);
            EXPECT_TRUE(slots == reference) << "mask " << mask << " keys " << pattern;
            EXPECT_TRUE(lanes == reference) << "mask " << mask << " keys " << pattern;
            const int valid = __builtin_popcount(mask);
            EXPECT_EQ(took_branches != 0, valid <= 2) << "mask " << mask;
            if (took_branches) {
                EXPECT_TRUE(few == reference) << "mask " << mask << " keys " << pattern;
                ++branches;
            }
        }
    }
    EXPECT_EQ(branches, 11u * 256u) << "masks with at most two valid slots: 1 + 4 + 6";
}

}  // namespace
}  // namespace bvhsim::isa::test
