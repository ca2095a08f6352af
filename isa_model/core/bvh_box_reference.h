/*
 * bvh_box_reference.h: a box node's child boxes and the ray/box test, in their reference form:
 * one child at a time, as docs/instruction.md §5 and §6 state them.
 *
 * Sources: the node layouts of gpurt BoxNode1_0.hlsli and RADV radv_bvh_box32_node /
 * radv_bvh_box16_node (docs/instruction.md §5); the slab test of gpurt IntersectCommon.hlsl,
 * fast_intersect_bbox and IntersectNodeBvh4, the emulation AMD uses when USE_HW_INTRINSIC == 0
 * (docs/instruction.md §6). Every operation is one fp32 operation, rounded to nearest even, in
 * the order written.
 *
 * These functions are the definition. The instruction runs tuned forms of the same rules
 * (bvh_box_slots.h: four slots at once; bvh_box_lanes.h: four vector lanes), which must give
 * these bits on every output word; tests/isa_model compares them (bvh_intersect_reference.h).
 */
#ifndef BVH_BOX_REFERENCE_H
#define BVH_BOX_REFERENCE_H

#include "bvh_layout.h"
#include "bvh_operands.h"

/* 2^-24: box_grow counts units of 2^-24 of t1 (docs/instruction.md §6: "t1 * (1 + box_grow *
 * 2^-24)"). */
#define BVH_BOX_GROW_UNIT 5.9604644775390625e-8f

/* One child's axis-aligned box. */
typedef struct BvhAabb {
    bvh_f32 min[3];
    bvh_f32 max[3];
} BvhAabb;

/*
 * box32 decode (docs/instruction.md §5, type 5): child i's box is six fp32 words at byte
 * 16 + 24 i, in the order min.x, min.y, min.z, max.x, max.y, max.z.
 */
BVH_FN BvhAabb bvh_box32_child_box(const BvhNodeMemory* memory, bvh_u64 node_word, bvh_u32 i) {
    BvhAabb box;
    bvh_u64 w = node_word + BVH_BOX32_BOUNDS_WORD + 6u * i;
    bvh_u32 a;
    for (a = 0u; a < 3u; ++a) {
        box.min[a] = bvh_load_f32(memory->words, w + a);
        box.max[a] = bvh_load_f32(memory->words, w + 3u + a);
    }
    return box;
}

/*
 * box16 decode (docs/instruction.md §5, type 4): child i's box is six binary16 values at byte
 * 16 + 12 i, two to a dword, low half first:
 *   dword 0 = min.x | min.y << 16 ; dword 1 = min.z | max.x << 16 ; dword 2 = max.y | max.z << 16
 * Each half widens to fp32 exactly (bvh_half_to_f32). A box16 node has no emissive mask.
 */
BVH_FN BvhAabb bvh_box16_child_box(const BvhNodeMemory* memory, bvh_u64 node_word, bvh_u32 i) {
    BvhAabb box;
    bvh_u64 w = node_word + BVH_BOX16_BOUNDS_WORD + 3u * i;
    bvh_u32 halves[6]; /* min.x, min.y, min.z, max.x, max.y, max.z */
    bvh_u32 k;
    for (k = 0u; k < 6u; ++k)
        halves[k] = (bvh_load_u32(memory->words, w + k / 2u) >> (16u * (k % 2u))) & 0xffffu;
    for (k = 0u; k < 3u; ++k) {
        box.min[k] = bvh_half_to_f32(halves[k]);
        box.max[k] = bvh_half_to_f32(halves[3u + k]);
    }
    return box;
}

/* Child i's box of a box node of type `type` (BVH_NODE_BOX32 or BVH_NODE_BOX16). */
BVH_FN BvhAabb bvh_child_box(const BvhNodeMemory* memory, bvh_u64 node_word, bvh_u32 type,
                             bvh_u32 i) {
    return type == BVH_NODE_BOX32 ? bvh_box32_child_box(memory, node_word, i)
                                  : bvh_box16_child_box(memory, node_word, i);
}

/* What one child's slab test yields for the rest of the instruction. */
typedef struct BvhSlabHit {
    bvh_f32 near_t[3]; /* near-plane distance per axis (the LOD word's entry axis) */
    bvh_f32 t_enter;   /* NaN-ignoring max of near_t, unclamped (the LOD test's origin check) */
    bvh_f32 t0;        /* max(t_enter, +0), or +inf for a forced miss: the sort key, dist29 */
    bvh_i32 hit;       /* t0 <= t1 * (1 + box_grow * 2^-24) */
} BvhSlabHit;

/*
 * The slab test of one child (docs/instruction.md §6):
 *   lo_a = (min_a - org_a) * inv_a ; hi_a = (max_a - org_a) * inv_a      for a in x, y, z
 *   near_a, far_a = inv_a >= 0 ? (lo_a, hi_a) : (hi_a, lo_a)              (-0 counts as >= 0)
 *   t_enter = max(max(near_x, near_y), near_z) ; t_exit = min(min(far_x, far_y), far_z)
 *   t0 = max(t_enter, 0) ; t1 = min(t_exit, ray_extent)
 *   NaN t_enter or NaN t_exit: forced miss (t0 = +inf, t1 = -inf)
 *   hit = t0 <= t1 * (1 + box_grow * 2^-24)                              equality hits
 * max and min ignore a NaN operand (bvh_max, bvh_min: HLSL max/min). inv_dir is used as given:
 * the hardware never computes it. An origin on a slab plane with a zero direction gives
 * 0 * inf = NaN in that axis only, which max and min drop: a conservative hit.
 */
BVH_FN BvhSlabHit bvh_slab_test(const BvhRay* ray, const BvhAabb* box, bvh_u32 box_grow) {
    BvhSlabHit out;
    bvh_f32 far_t[3], t_exit, t1;
    bvh_u32 a;
    for (a = 0u; a < 3u; ++a) {
        bvh_f32 lo = (box->min[a] - ray->origin[a]) * ray->inv_dir[a];
        bvh_f32 hi = (box->max[a] - ray->origin[a]) * ray->inv_dir[a];
        bvh_i32 forward = ray->inv_dir[a] >= 0.0f;
        out.near_t[a] = forward ? lo : hi;
        far_t[a] = forward ? hi : lo;
    }
    out.t_enter = bvh_max(bvh_max(out.near_t[0], out.near_t[1]), out.near_t[2]);
    t_exit = bvh_min(bvh_min(far_t[0], far_t[1]), far_t[2]);
    out.t0 = bvh_max(out.t_enter, 0.0f);
    t1 = bvh_min(t_exit, ray->extent);
    if (bvh_is_nan(out.t_enter) || bvh_is_nan(t_exit)) {
        out.t0 = bvh_pos_inf();
        t1 = bvh_neg_inf();
    }
    out.hit = out.t0 <= t1 * (1.0f + (bvh_f32)box_grow * BVH_BOX_GROW_UNIT);
    return out;
}

#endif /* BVH_BOX_REFERENCE_H */
