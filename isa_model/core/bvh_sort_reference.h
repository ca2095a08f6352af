/*
 * bvh_sort_reference.h: the sort of a box node's four results (box_sort_en = 1), in its
 * reference form (docs/instruction.md §6, "Sort": gpurt IntersectCommon.hlsl, the SORT macro of
 * IntersectNodeBvh4, identical in AMD's Cycles kernels). RDNA2 has only this "closest" order,
 * keyed on each child's t0 (gpurt TraceRay1_1.hlsl passes closest or none).
 *
 * The instruction runs tuned forms (bvh_box_slots.h: selects; bvh_box_lanes.h: two exchanges a
 * lane pair at a time; bvh_box32_path.h: branches when at most two children are hit), which
 * must give these bits; tests/isa_model compares them.
 */
#ifndef BVH_SORT_REFERENCE_H
#define BVH_SORT_REFERENCE_H

#include "bvh_node_pointer.h"

/*
 * CE(a, b): swap slots a and b (the result pointer, its key and the LOD word that travels with
 * the pointer) when
 *   (out_b != INVALID && key_b < key_a) || out_a == INVALID
 * The compare is strict, so equal keys never swap; INVALID results sink to the end.
 */
BVH_FN void bvh_compare_exchange_reference(bvh_u32 out[4], bvh_f32 key[4], bvh_u32 approx[4],
                                           bvh_u32 a, bvh_u32 b) {
    if ((out[b] != BVH_INVALID_NODE && key[b] < key[a]) || out[a] == BVH_INVALID_NODE) {
        bvh_u32 out_a = out[a], approx_a = approx[a];
        bvh_f32 key_a = key[a];
        out[a] = out[b];
        key[a] = key[b];
        approx[a] = approx[b];
        out[b] = out_a;
        key[b] = key_a;
        approx[b] = approx_a;
    }
}

/* The network CE(0,2) CE(1,3) CE(0,1) CE(2,3) CE(1,2). It is not a stable sort in general; it
 * is reproduced exactly, ties included. */
BVH_FN void bvh_sort_children_reference(bvh_u32 out[4], bvh_f32 key[4], bvh_u32 approx[4]) {
    bvh_compare_exchange_reference(out, key, approx, 0u, 2u);
    bvh_compare_exchange_reference(out, key, approx, 1u, 3u);
    bvh_compare_exchange_reference(out, key, approx, 0u, 1u);
    bvh_compare_exchange_reference(out, key, approx, 2u, 3u);
    bvh_compare_exchange_reference(out, key, approx, 1u, 2u);
}

#endif /* BVH_SORT_REFERENCE_H */
