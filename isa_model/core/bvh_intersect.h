/*
 * bvh_intersect.h: image_bvh_intersect_ray and image_bvh_intersect_ray_lod composed from the
 * rules in the neighbouring headers. One node fetch, one test, four result words (and, for
 * the extension, four approx words); no traversal (docs/instruction.md
 * §1: "The hardware fetches one node, tests it, and returns 4 dwords").
 */
#ifndef BVH_INTERSECT_H
#define BVH_INTERSECT_H

#include "bvh_descriptor.h"
#include "bvh_layout.h"
#include "bvh_lod.h"
#include "bvh_triangle_test.h"

/* Model options that are not part of the instruction's operands. */
#define BVH_OPTION_WATERTIGHT 1u /* triangle test: Woop et al. instead of gpurt's emulation */

typedef struct BvhNodeMemory {
    BVH_GLOBAL const bvh_u32* words; /* word 0 = the byte at T#.base_address * 256 */
    bvh_u64 word_count;
} BvhNodeMemory;

BVH_FN void bvh_fill_result(bvh_u32 result[4], bvh_u32 approx[4], bvh_u32 value) {
    bvh_u32 i;
    for (i = 0u; i < 4u; ++i) {
        result[i] = value;
        approx[i] = 0u;
    }
}

/*
 * Bounds check against T#.size ("number of 64 B nodes - 1, used for bounds checking", §3).
 * What the hardware returns out of bounds is not documented (§13 question 7); this model
 * returns all ones, as for a user node, so a traversal sees "no children, no hit". The node
 * must also lie inside the simulator's memory, whatever the descriptor claims.
 */
BVH_FN bvh_i32 bvh_node_in_bounds(const BvhNodeMemory* memory, const BvhDescriptor* desc,
                                  bvh_u32 node_pointer) {
    bvh_u64 first = (bvh_u64)bvh_node_index(node_pointer);
    bvh_u64 last = first + (bvh_u64)bvh_node_slots(bvh_node_type(node_pointer)) - 1u;
    return last <= desc->size && (last + 1u) * 16u <= memory->word_count;
}

/* Reads the four child boxes of a box32 (fp32) or box16 (fp16, widened exactly) node. A box32's
 * bounds are written a plane at a time (the four slots of min[a], then of max[a]), so that a
 * host compiler stores each plane in one vector store that the box test's vector load can take
 * straight from the store buffer. */
BVH_FN void bvh_load_child_boxes(const BvhNodeMemory* memory, bvh_u64 node_word, bvh_u32 type,
                                 BvhBoxBounds* box) {
    bvh_u32 i, a;
    if (type == BVH_NODE_BOX32) {
        bvh_u64 w = node_word + BVH_BOX32_BOUNDS_WORD;
        for (a = 0u; a < 3u; ++a) {
            for (i = 0u; i < 4u; ++i) box->min[a][i] = bvh_load_f32(memory->words, w + 6u * i + a);
            for (i = 0u; i < 4u; ++i)
                box->max[a][i] = bvh_load_f32(memory->words, w + 6u * i + 3u + a);
        }
        return;
    }
    for (i = 0u; i < 4u; ++i) {
        bvh_u64 w = node_word + BVH_BOX16_BOUNDS_WORD + 3u * i;
        bvh_u32 halves[6];
        for (a = 0u; a < 6u; ++a)
            halves[a] = (bvh_load_u32(memory->words, w + a / 2u) >> (16u * (a % 2u))) & 0xffffu;
        for (a = 0u; a < 3u; ++a) {
            box->min[a][i] = bvh_half_to_f32(halves[a]);
            box->max[a][i] = bvh_half_to_f32(halves[3u + a]);
        }
    }
}

/*
 * A box node (§6): four slab tests, then the sort network when box_sort_en = 1 (Closest: the
 * key is t0). With box_sort_en = 0 the results stay in node order with holes, as in the
 * emulation (§13 question 4). The extension's approx word of each hit child travels with its
 * pointer through the sort. A box16 node has no emissive mask: the encoder writes a node whose
 * subtree holds an emitter as box32 (docs/instruction.md §14), so a box16 node's mask is 0 and
 * the extension tests its children on their decoded (outward-rounded) boxes.
 */
BVH_FN_OUTLINED void bvh_intersect_box(const BvhNodeMemory* memory, const BvhDescriptor* desc,
                                       bvh_u32 node_pointer, const BvhRay* ray,
                                       const BvhLodOperands* lod, bvh_i32 lod_enabled,
                                       bvh_u32 result[4], bvh_u32 approx[4]) {
    bvh_u32 type = bvh_node_type(node_pointer);
    bvh_u64 node_word = bvh_node_byte_offset(node_pointer) / 4u;
    bvh_u32 emissive_mask = 0u; /* box16: no emitter below it, by construction */
    BvhBoxBounds box;
    BvhBoxHits hits;
    bvh_u32 i;
    if (type == BVH_NODE_BOX32)
        emissive_mask =
            bvh_load_u32(memory->words, node_word + BVH_BOX32_EMISSIVE_MASK_WORD) & 0xfu;
    bvh_load_child_boxes(memory, node_word, type, &box);
    bvh_box_test(ray, &box, desc->box_grow, &hits);
    for (i = 0u; i < 4u; ++i) {
        bvh_u32 child = bvh_load_u32(memory->words, node_word + BVH_BOX32_CHILD_WORD + i);
        result[i] = hits.hit[i] ? child : BVH_INVALID_NODE;
        approx[i] = 0u;
    }
    /* The LOD words depend on each child's own test only: a loop of their own keeps the
     * baseline instruction's loop free of the extension's test. */
    if (lod_enabled) {
        for (i = 0u; i < 4u; ++i) {
            if (result[i] == BVH_INVALID_NODE) continue;
            bvh_u32 accept = bvh_lod_accept(ray, &hits, i, &box, (emissive_mask >> i) & 1u, lod);
            approx[i] = bvh_approx_word(accept, bvh_box_entry_axis(&hits, i), hits.t0[i]);
        }
    }
    if (desc->box_sort) bvh_sort_children(result, hits.t0, approx);
}

/*
 * Reads a box32 node's four child boxes as six planes (lane i = child i): each child's six
 * words are read as two overlapping vectors (min.xyz max.x, then min.z max.xyz) and
 * transposed, so the planes never pass through memory.
 */
BVH_FN void bvh_load_box32_planes(const BvhNodeMemory* memory, bvh_u64 node_word,
                                  BvhBoxPlanes* box) {
    bvh_u64 w = node_word + BVH_BOX32_BOUNDS_WORD;
    bvh_f32x4 low0 = bvh_f32x4_load(memory->words, w);
    bvh_f32x4 low1 = bvh_f32x4_load(memory->words, w + 6u);
    bvh_f32x4 low2 = bvh_f32x4_load(memory->words, w + 12u);
    bvh_f32x4 low3 = bvh_f32x4_load(memory->words, w + 18u);
    bvh_f32x4 high0 = bvh_f32x4_load(memory->words, w + 2u);
    bvh_f32x4 high1 = bvh_f32x4_load(memory->words, w + 8u);
    bvh_f32x4 high2 = bvh_f32x4_load(memory->words, w + 14u);
    bvh_f32x4 high3 = bvh_f32x4_load(memory->words, w + 20u);
    bvh_f32x4 xy01 = BVH_SHUFFLE4(bvh_f32x4, low0, low1, 0, 4, 1, 5);
    bvh_f32x4 xy23 = BVH_SHUFFLE4(bvh_f32x4, low2, low3, 0, 4, 1, 5);
    bvh_f32x4 zw01 = BVH_SHUFFLE4(bvh_f32x4, low0, low1, 2, 6, 3, 7);
    bvh_f32x4 zw23 = BVH_SHUFFLE4(bvh_f32x4, low2, low3, 2, 6, 3, 7);
    bvh_f32x4 yz01 = BVH_SHUFFLE4(bvh_f32x4, high0, high1, 2, 6, 3, 7);
    bvh_f32x4 yz23 = BVH_SHUFFLE4(bvh_f32x4, high2, high3, 2, 6, 3, 7);
    box->min[0] = BVH_SHUFFLE4(bvh_f32x4, xy01, xy23, 0, 1, 4, 5);
    box->min[1] = BVH_SHUFFLE4(bvh_f32x4, xy01, xy23, 2, 3, 6, 7);
    box->min[2] = BVH_SHUFFLE4(bvh_f32x4, zw01, zw23, 0, 1, 4, 5);
    box->max[0] = BVH_SHUFFLE4(bvh_f32x4, zw01, zw23, 2, 3, 6, 7);
    box->max[1] = BVH_SHUFFLE4(bvh_f32x4, yz01, yz23, 0, 1, 4, 5);
    box->max[2] = BVH_SHUFFLE4(bvh_f32x4, yz01, yz23, 2, 3, 6, 7);
}

/* The LOD words of a box32 node (the loop of bvh_intersect_box), from the vector test's
 * planes and distances stored back by slot. Out of line: the baseline instruction's path
 * then needs no stack frame. */
BVH_FN_OUTLINED bvh_u32x4 bvh_box32_approx(const BvhRay* ray, const BvhBoxPlanes* planes,
                                           const BvhBoxHits4* hits4, bvh_u32x4 out,
                                           bvh_u32 emissive_mask, const BvhLodOperands* lod) {
    BvhBoxBounds box;
    BvhBoxHits hits;
    bvh_u32 result[4], approx[4];
    bvh_u32 a, i;
    for (a = 0u; a < 3u; ++a) {
        bvh_f32x4_store(planes->min[a], box.min[a]);
        bvh_f32x4_store(planes->max[a], box.max[a]);
        bvh_f32x4_store(hits4->near_t[a], hits.near_t[a]);
    }
    bvh_f32x4_store(hits4->t_enter, hits.t_enter);
    bvh_f32x4_store(hits4->t0, hits.t0);
    bvh_i32x4_store(hits4->hit & bvh_i32x4_splat(1), hits.hit);
    bvh_u32x4_store(out, result);
    for (i = 0u; i < 4u; ++i) {
        bvh_u32 accept;
        approx[i] = 0u;
        if (result[i] == BVH_INVALID_NODE) continue;
        accept = bvh_lod_accept(ray, &hits, i, &box, (emissive_mask >> i) & 1u, lod);
        approx[i] = bvh_approx_word(accept, bvh_box_entry_axis(&hits, i), hits.t0[i]);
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
        approx4 = bvh_box32_approx(ray, &planes_for_lod, &hits_for_lod, out, emissive_mask, lod);
    }
    key = hits.t0;
    if (desc->box_sort &&
        bvh_take_few_children(memory, node_word, out, key, approx4, result, approx))
        return;
    if (desc->box_sort) bvh_sort_children4(&out, &key, &approx4, lod_enabled);
    bvh_u32x4_store(out, result);
    bvh_u32x4_store(approx4, approx);
}

/*
 * A triangle node (§7): the test on the vertices of this triangle type, then the return mode
 * of T#.triangle_return_mode (§7.1):
 *   mode 1: {t_num, t_den, I_num, J_num} with the I/J swizzle of the type's ID byte (§7.3)
 *   mode 0: {t_num, t_den, triangle_id, hit_status}. Their contents are not documented (§13
 *           question 2); this model returns the whole ID dword at byte 60 and 1 for a hit.
 */
BVH_FN_OUTLINED void bvh_intersect_triangle(const BvhNodeMemory* memory, const BvhDescriptor* desc,
                                            bvh_u32 node_pointer, const BvhRay* ray,
                                            bvh_u32 options, bvh_u32 result[4], bvh_u32 approx[4]) {
    bvh_u32 type = bvh_node_type(node_pointer);
    bvh_u64 node_word = bvh_node_byte_offset(node_pointer) / 4u;
    bvh_u32 triangle_id = bvh_load_u32(memory->words, node_word + BVH_TRIANGLE_ID_WORD);
    bvh_f32 vertex[3][3];
    bvh_u32 k, a;
    BvhTriangleHit hit;
    for (k = 0u; k < 3u; ++k) {
        bvh_u64 w = node_word + 3u * bvh_triangle_vertex_slot(type, k);
        for (a = 0u; a < 3u; ++a) vertex[k][a] = bvh_load_f32(memory->words, w + a);
    }
    if (options & BVH_OPTION_WATERTIGHT)
        hit = bvh_triangle_test_watertight(ray, vertex[0], vertex[1], vertex[2]);
    else
        hit = bvh_triangle_test_emulation(ray, vertex[0], vertex[1], vertex[2]);
    result[0] = bvh_result_bits(hit.t_num);
    result[1] = bvh_result_bits(hit.t_den);
    if (desc->triangle_return_mode) {
        bvh_f32 i_out, j_out;
        bvh_swizzle_barycentrics(&hit, (triangle_id >> (8u * type)) & 0xffu, &i_out, &j_out);
        result[2] = bvh_result_bits(i_out);
        result[3] = bvh_result_bits(j_out);
    } else {
        result[2] = triangle_id;
        result[3] = hit.hit;
    }
    for (k = 0u; k < 4u; ++k) approx[k] = 0u;
}

/*
 * The instruction. `lod_enabled` = 0 is image_bvh_intersect_ray (approx is all zero);
 * `lod_enabled` = 1 is image_bvh_intersect_ray_lod, whose result words are bit-identical to
 * the baseline's on the same operands. User nodes (types 6, 7) return all ones (§4.4, §8:
 * "User defined node. HW returns -1").
 */
BVH_FN void bvh_intersect(const BvhNodeMemory* memory, const BvhDescriptor* desc,
                          bvh_u32 node_pointer, const BvhRay* ray, const BvhLodOperands* lod,
                          bvh_i32 lod_enabled, bvh_u32 options, bvh_u32 result[4],
                          bvh_u32 approx[4]) {
    bvh_u32 type = bvh_node_type(node_pointer);
    if (!bvh_node_in_bounds(memory, desc, node_pointer) || type >= BVH_NODE_USER_0) {
        bvh_fill_result(result, approx, BVH_INVALID_NODE);
    } else if (type == BVH_NODE_BOX32) {
        bvh_intersect_box32(memory, desc, node_pointer, ray, lod, lod_enabled, result, approx);
    } else if (bvh_is_box_type(type)) {
        bvh_intersect_box(memory, desc, node_pointer, ray, lod, lod_enabled, result, approx);
    } else {
        bvh_intersect_triangle(memory, desc, node_pointer, ray, options, result, approx);
    }
}

#endif /* BVH_INTERSECT_H */
