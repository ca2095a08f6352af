/*
 * bvh_intersect_reference.h: image_bvh_intersect_ray and image_bvh_intersect_ray_lod in their
 * reference form, composed from the reference rules: one node fetch, one test, four result
 * words (and, for the extension, four approx words); no traversal (docs/instruction.md §1:
 * "The hardware fetches one node, tests it, and returns 4 dwords").
 *
 *   bvh_box_reference.h            box32 and box16 decode, the slab test (§5, §6)
 *   bvh_sort_reference.h           the sort network (§6, "Sort")
 *   bvh_lod_reference.h            the LOD test (§14)
 *   bvh_approx_word_reference.h    the LOD result packing: entry axis, dist29 (§14)
 *   bvh_triangle_reference.h       the triangle test and the barycentric swizzle (§7)
 *
 * The instruction the backends run is bvh_intersect (bvh_intersect.h): the bounds check and
 * the triangle node below as written, and tuned box paths that give this file's bits on every
 * output word (tests/isa_model compares them on random and adversarial nodes).
 */
#ifndef BVH_INTERSECT_REFERENCE_H
#define BVH_INTERSECT_REFERENCE_H

#include "bvh_descriptor.h"
#include "bvh_lod_reference.h"
#include "bvh_sort_reference.h"
#include "bvh_triangle_reference.h"

/* Model options that are not part of the instruction's operands. */
#define BVH_OPTION_WATERTIGHT 1u /* triangle test: Woop et al. instead of gpurt's emulation */

BVH_FN void bvh_fill_result(bvh_u32 result[4], bvh_u32 approx[4], bvh_u32 value) {
    bvh_u32 i;
    for (i = 0u; i < 4u; ++i) {
        result[i] = value;
        approx[i] = 0u;
    }
}

/*
 * Bounds check against T#.size ("number of 64 B nodes - 1, used for bounds checking",
 * docs/instruction.md §3). What the hardware returns out of bounds is not documented (§13
 * question 7); this model returns all ones, as for a user node, so a traversal sees "no
 * children, no hit". The node must also lie inside the simulator's memory, whatever the
 * descriptor claims.
 */
BVH_FN bvh_i32 bvh_node_in_bounds(const BvhNodeMemory* memory, const BvhDescriptor* desc,
                                  bvh_u32 node_pointer) {
    bvh_u64 first = (bvh_u64)bvh_node_index(node_pointer);
    bvh_u64 last = first + (bvh_u64)bvh_node_slots(bvh_node_type(node_pointer)) - 1u;
    return last <= desc->size && (last + 1u) * 16u <= memory->word_count;
}

/*
 * A box node (docs/instruction.md §6), child by child:
 *   box_i = the decoded box of child i (box32: fp32; box16: fp16 widened exactly)
 *   result_i = slab_test(box_i).hit ? child_pointer_i : INVALID
 *   approx_i = result_i != INVALID && lod_enabled ? LOD word of child i : 0
 *   box_sort_en = 1: sort (result, t0, approx) by t0 with the network
 * With box_sort_en = 0 the results stay in node order with holes, as in the emulation (§13
 * question 4); each approx word travels with its pointer through the sort. A box16 node has
 * no emissive mask: the encoder writes a node whose subtree holds an emitter as box32 (§14),
 * so a box16 node's mask is 0 and the extension tests its children on their decoded
 * (outward-rounded) boxes.
 */
BVH_FN void bvh_intersect_box_reference(const BvhNodeMemory* memory, const BvhDescriptor* desc,
                                        bvh_u32 node_pointer, const BvhRay* ray,
                                        const BvhLodOperands* lod, bvh_i32 lod_enabled,
                                        bvh_u32 result[4], bvh_u32 approx[4]) {
    bvh_u32 type = bvh_node_type(node_pointer);
    bvh_u64 node_word = bvh_node_byte_offset(node_pointer) / 4u;
    bvh_u32 emissive_mask = 0u;
    bvh_f32 key[4];
    bvh_u32 i;
    if (type == BVH_NODE_BOX32)
        emissive_mask =
            bvh_load_u32(memory->words, node_word + BVH_BOX32_EMISSIVE_MASK_WORD) & 0xfu;
    for (i = 0u; i < 4u; ++i) {
        BvhAabb box = bvh_child_box(memory, node_word, type, i);
        BvhSlabHit slab = bvh_slab_test(ray, &box, desc->box_grow);
        bvh_u32 child = bvh_load_u32(memory->words, node_word + BVH_BOX32_CHILD_WORD + i);
        result[i] = slab.hit ? child : BVH_INVALID_NODE;
        approx[i] = 0u;
        if (lod_enabled && result[i] != BVH_INVALID_NODE)
            approx[i] =
                bvh_lod_child_word(memory, child, ray, &box, &slab, (emissive_mask >> i) & 1u, lod);
        key[i] = slab.t0;
    }
    if (desc->box_sort) bvh_sort_children_reference(result, key, approx);
}

/*
 * A triangle node (docs/instruction.md §7): the test on the vertices of this triangle type,
 * then the return mode of T#.triangle_return_mode:
 *   mode 1: {t_num, t_den, I_num, J_num} with the I/J swizzle of the type's ID byte
 *   mode 0: {t_num, t_den, triangle_id, hit_status}. Their contents are not documented (§13
 *           question 2); this model returns the whole ID dword at byte 60 and 1 for a hit.
 * The instruction runs this function as written.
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
 * the baseline's on the same operands. User nodes (types 6, 7) return all ones
 * (docs/instruction.md §4, §8: "User defined node. HW returns -1"), and so does a node out of
 * bounds.
 */
BVH_FN void bvh_intersect_reference(const BvhNodeMemory* memory, const BvhDescriptor* desc,
                                    bvh_u32 node_pointer, const BvhRay* ray,
                                    const BvhLodOperands* lod, bvh_i32 lod_enabled, bvh_u32 options,
                                    bvh_u32 result[4], bvh_u32 approx[4]) {
    bvh_u32 type = bvh_node_type(node_pointer);
    if (!bvh_node_in_bounds(memory, desc, node_pointer) || type >= BVH_NODE_USER_0)
        bvh_fill_result(result, approx, BVH_INVALID_NODE);
    else if (bvh_is_box_type(type))
        bvh_intersect_box_reference(memory, desc, node_pointer, ray, lod, lod_enabled, result,
                                    approx);
    else
        bvh_intersect_triangle(memory, desc, node_pointer, ray, options, result, approx);
}

#endif /* BVH_INTERSECT_REFERENCE_H */
