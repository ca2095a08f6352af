/*
 * bvh_box32_path.h: the box node of bvh_intersect_box_reference (bvh_intersect_reference.h)
 * tuned for box32 nodes, the node type of most of a BVH: the four children in vector lanes
 * (bvh_box_lanes.h), the LOD words out of line, and the sort's result written by branches when
 * at most two children are hit. It gives the reference's bits on every output word; the lane
 * tests of tests/isa_model compare the two in every clone the host can run (bvh_vector4.h).
 */
#ifndef BVH_BOX32_PATH_H
#define BVH_BOX32_PATH_H

#include "bvh_box_lanes.h"
#include "bvh_descriptor.h"
#include "bvh_lod_reference.h"

/* The LOD words of a box32 node (bvh_lod_child_word of each valid child), from the vector
 * test's planes and distances stored back by slot. Out of line: the baseline instruction's
 * path then needs no stack frame. */
BVH_FN_OUTLINED bvh_u32x4 bvh_box32_approx(const BvhNodeMemory* memory, const BvhRay* ray,
                                           const BvhBoxPlanes* planes, const BvhBoxHits4* hits4,
                                           bvh_u32x4 out, bvh_u32 emissive_mask,
                                           const BvhLodOperands* lod) {
    bvh_f32 min[3][4], max[3][4], near_t[3][4], t_enter[4], t0[4];
    bvh_i32 hit[4];
    bvh_u32 result[4], approx[4];
    bvh_u32 a, i;
    for (a = 0u; a < 3u; ++a) {
        bvh_f32x4_store(planes->min[a], min[a]);
        bvh_f32x4_store(planes->max[a], max[a]);
        bvh_f32x4_store(hits4->near_t[a], near_t[a]);
    }
    bvh_f32x4_store(hits4->t_enter, t_enter);
    bvh_f32x4_store(hits4->t0, t0);
    bvh_i32x4_store(hits4->hit & bvh_i32x4_splat(1), hit);
    bvh_u32x4_store(out, result);
    for (i = 0u; i < 4u; ++i) {
        BvhAabb box;
        BvhSlabHit slab;
        approx[i] = 0u;
        if (result[i] == BVH_INVALID_NODE) continue;
        for (a = 0u; a < 3u; ++a) {
            box.min[a] = min[a][i];
            box.max[a] = max[a][i];
            slab.near_t[a] = near_t[a][i];
        }
        slab.t_enter = t_enter[i];
        slab.t0 = t0[i];
        slab.hit = hit[i];
        approx[i] =
            bvh_lod_child_word(memory, result[i], ray, &box, &slab, (emissive_mask >> i) & 1u, lod);
    }
    return bvh_u32x4_load(approx, 0u);
}

/*
 * Two valid slots a < b: the network puts b first when its key is smaller; on equal keys a
 * stays first, except for slots 1 and 2, whose last exchange CE(1,2) swaps them.
 */
BVH_FN void bvh_take_child_pair(const BvhNodeMemory* memory, bvh_u64 node_word, bvh_u32 a,
                                bvh_u32 b, const bvh_f32 key[4], const bvh_u32 approx4[4],
                                bvh_u32 result[4], bvh_u32 approx[4]) {
    bvh_u64 w = node_word + BVH_BOX32_CHILD_WORD;
    bvh_i32 b_first = a == 1u && b == 2u ? !(key[a] < key[b]) : key[b] < key[a];
    if (b_first) {
        result[0] = bvh_load_u32(memory->words, w + b);
        result[1] = bvh_load_u32(memory->words, w + a);
        approx[0] = approx4[b];
        approx[1] = approx4[a];
    } else {
        result[0] = bvh_load_u32(memory->words, w + a);
        result[1] = bvh_load_u32(memory->words, w + b);
        approx[0] = approx4[a];
        approx[1] = approx4[b];
    }
}

/*
 * The sort's result when at most two children are valid, written as branches on the valid
 * slots and keys, each result read again from node memory, so that the traversal's next node
 * depends on branches the CPU predicts rather than on the box test's arithmetic (a CPU then
 * starts the next node's fetch before this node's test is done; docs/traversal.md §1). One
 * valid entry ends in slot 0: the network moves valid entries below INVALID ones (an INVALID
 * slot's approx word is 0).
 * Returns 0, writing nothing, when three or four are valid.
 */
BVH_FN bvh_i32 bvh_take_few_children(const BvhNodeMemory* memory, bvh_u64 node_word, bvh_u32x4 out,
                                     bvh_f32x4 key4, bvh_u32x4 approx4, bvh_u32 result[4],
                                     bvh_u32 approx[4]) {
    bvh_i32x4 valid = out != bvh_u32x4_splat(BVH_INVALID_NODE);
    bvh_u32 mask = bvh_lane_bits4(valid);
    bvh_u64 w = node_word + BVH_BOX32_CHILD_WORD;
    bvh_f32 key[4];
    bvh_u32 words[4], i, rest = mask & (mask - 1u);
    if (rest & (rest - 1u)) return 0; /* three or four valid */
    bvh_u32x4_store(approx4, words);
    bvh_f32x4_store(key4, key);
    for (i = 0u; i < 4u; ++i) {
        result[i] = BVH_INVALID_NODE;
        approx[i] = 0u;
    }
    switch (mask) {
        case 0u:
            break;
        case 1u:
            result[0] = bvh_load_u32(memory->words, w);
            approx[0] = words[0];
            break;
        case 2u:
            result[0] = bvh_load_u32(memory->words, w + 1u);
            approx[0] = words[1];
            break;
        case 4u:
            result[0] = bvh_load_u32(memory->words, w + 2u);
            approx[0] = words[2];
            break;
        case 8u:
            result[0] = bvh_load_u32(memory->words, w + 3u);
            approx[0] = words[3];
            break;
        case 3u:
            bvh_take_child_pair(memory, node_word, 0u, 1u, key, words, result, approx);
            break;
        case 5u:
            bvh_take_child_pair(memory, node_word, 0u, 2u, key, words, result, approx);
            break;
        case 9u:
            bvh_take_child_pair(memory, node_word, 0u, 3u, key, words, result, approx);
            break;
        case 6u:
            bvh_take_child_pair(memory, node_word, 1u, 2u, key, words, result, approx);
            break;
        case 10u:
            bvh_take_child_pair(memory, node_word, 1u, 3u, key, words, result, approx);
            break;
        default:
            bvh_take_child_pair(memory, node_word, 2u, 3u, key, words, result, approx);
            break;
    }
    return 1;
}

/* bvh_intersect_box for a box32 node, with the four children in vector lanes. */
BVH_FN_OUTLINED_VECTOR void bvh_intersect_box32(const BvhNodeMemory* memory,
                                                const BvhDescriptor* desc, bvh_u32 node_pointer,
                                                const BvhRay* ray, const BvhLodOperands* lod,
                                                bvh_i32 lod_enabled, bvh_u32 result[4],
                                                bvh_u32 approx[4]) {
    bvh_u64 node_word = bvh_node_byte_offset(node_pointer) / 4u;
    BvhBoxPlanes planes;
    BvhBoxHits4 hits;
    bvh_u32x4 children, out, approx4 = bvh_u32x4_splat(0u);
    bvh_f32x4 key;
    bvh_load_box32_planes(memory, node_word, &planes);
    bvh_box_test4(ray, &planes, desc->box_grow, &hits);
    children = bvh_u32x4_load(memory->words, node_word + BVH_BOX32_CHILD_WORD);
    out = BVH_SELECT4(hits.hit, children, bvh_u32x4_splat(BVH_INVALID_NODE));
    if (lod_enabled) {
        /* Copies whose address is taken here only, so the baseline path keeps the planes and
         * distances in registers instead of storing them for the call. */
        BvhBoxPlanes planes_for_lod = planes;
        BvhBoxHits4 hits_for_lod = hits;
        bvh_u32 emissive_mask =
            bvh_load_u32(memory->words, node_word + BVH_BOX32_EMISSIVE_MASK_WORD) & 0xfu;
        approx4 =
            bvh_box32_approx(memory, ray, &planes_for_lod, &hits_for_lod, out, emissive_mask, lod);
    }
    key = hits.t0;
    if (desc->box_sort &&
        bvh_take_few_children(memory, node_word, out, key, approx4, result, approx))
        return;
    if (desc->box_sort) bvh_sort_children4(&out, &key, &approx4, lod_enabled);
    bvh_u32x4_store(out, result);
    bvh_u32x4_store(approx4, approx);
}

#endif /* BVH_BOX32_PATH_H */
