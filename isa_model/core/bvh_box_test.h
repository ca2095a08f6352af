/*
 * bvh_box_test.h: the ray/box test of a box node and the sort of its four results.
 *
 * Source: shared/reference/rdna_bvh_instruction.md §6.2 (gpurt fast_intersect_bbox and
 * IntersectNodeBvh4, the emulation AMD uses when USE_HW_INTRINSIC == 0) and §6.3 (gpurt's
 * SORT macro, identical in AMD's Cycles kernels). Every operation is one fp32 operation,
 * rounded to nearest even, in the order written.
 */
#ifndef BVH_BOX_TEST_H
#define BVH_BOX_TEST_H

#include "bvh_operands.h"

/* 2^-24: box_grow counts units of 2^-24 of t1 (§6.2: "t1 * (1 + grow * 2^-24)"). */
#define BVH_BOX_GROW_UNIT 5.9604644775390625e-8f

typedef struct BvhBoxHit {
    bvh_f32 t_enter;    /* NaN-ignoring max of the three near-plane distances (unclamped) */
    bvh_f32 t_exit;     /* NaN-ignoring min of the three far-plane distances (unclamped) */
    bvh_f32 t0;         /* max(t_enter, +0), or +inf for a forced miss */
    bvh_f32 t1;         /* min(t_exit, ray_extent), or -inf for a forced miss */
    bvh_u32 hit;        /* t0 <= t1 * (1 + box_grow * 2^-24) */
    bvh_u32 entry_axis; /* axis whose near plane gives t_enter; 3 when t_enter <= 0 */
} BvhBoxHit;

/*
 * The entry axis, for the LOD extension's face code (shared/DESIGN.md §4). It is the axis
 * whose near-plane distance equals t_enter, found with the same NaN-ignoring comparisons as
 * t_enter itself. Tie rule (an edge or a corner of the box): the lowest axis wins, x before
 * y before z, because a later axis replaces the current one only when strictly greater. A
 * ray that starts inside the box or on its surface (t_enter <= 0) has no entry face: axis 3.
 */
BVH_FN bvh_u32 bvh_box_entry_axis(const bvh_f32 near_t[3], bvh_f32 t_enter) {
    bvh_u32 axis = 0u;
    bvh_f32 best = near_t[0];
    bvh_u32 a;
    if (!(t_enter > 0.0f)) return 3u;
    for (a = 1u; a < 3u; ++a) {
        if (bvh_is_nan(best) || near_t[a] > best) {
            if (!bvh_is_nan(near_t[a])) {
                best = near_t[a];
                axis = a;
            }
        }
    }
    return axis;
}

/*
 * One child's slab test (§6.2):
 *   lo_a = (min_a - org_a) * inv_a ; hi_a = (max_a - org_a) * inv_a      sub, then mul
 *   near_a = inv_a >= 0 ? lo_a : hi_a ; far_a = inv_a >= 0 ? hi_a : lo_a  (-0 >= 0 holds)
 *   t_enter = max(max(near_x, near_y), near_z) ; t_exit = min(min(far_x, far_y), far_z)
 *   t0 = max(t_enter, 0) ; t1 = min(t_exit, ray_extent)
 *   NaN t_enter or t_exit (all three axes NaN) -> forced miss: t0 = +inf, t1 = -inf
 *   hit = t0 <= t1 * (1 + grow * 2^-24)                                  equality hits
 * An origin on a slab plane with a zero direction gives 0 * inf = NaN in that axis only,
 * which the NaN-ignoring max/min drop: a conservative hit.
 */
BVH_FN BvhBoxHit bvh_box_test(const BvhRay* ray, const bvh_f32 box_min[3], const bvh_f32 box_max[3],
                              bvh_u32 box_grow) {
    BvhBoxHit out;
    bvh_f32 near_t[3];
    bvh_f32 far_t[3];
    bvh_f32 grow_factor = 1.0f + (bvh_f32)box_grow * BVH_BOX_GROW_UNIT;
    bvh_u32 a;
    for (a = 0u; a < 3u; ++a) {
        bvh_f32 lo = (box_min[a] - ray->origin[a]) * ray->inv_dir[a];
        bvh_f32 hi = (box_max[a] - ray->origin[a]) * ray->inv_dir[a];
        bvh_i32 positive = ray->inv_dir[a] >= 0.0f;
        near_t[a] = positive ? lo : hi;
        far_t[a] = positive ? hi : lo;
    }
    out.t_enter = bvh_max(bvh_max(near_t[0], near_t[1]), near_t[2]);
    out.t_exit = bvh_min(bvh_min(far_t[0], far_t[1]), far_t[2]);
    out.t0 = bvh_max(out.t_enter, 0.0f);
    out.t1 = bvh_min(out.t_exit, ray->extent);
    if (bvh_is_nan(out.t_enter) || bvh_is_nan(out.t_exit)) {
        out.t0 = bvh_pos_inf();
        out.t1 = bvh_neg_inf();
    }
    out.hit = out.t0 <= out.t1 * grow_factor ? 1u : 0u;
    out.entry_axis = bvh_box_entry_axis(near_t, out.t_enter);
    return out;
}

/*
 * One compare-exchange of the sort network (§6.3): swap slots a and b (pointer, key and the
 * LOD word that travels with the pointer) when
 *   (out_b != INVALID && key_b < key_a) || out_a == INVALID.
 * The compare is strict, so equal keys never swap; INVALID results sink to the end.
 */
BVH_FN void bvh_sort_exchange(bvh_u32 out[4], bvh_f32 key[4], bvh_u32 approx[4], bvh_u32 a,
                              bvh_u32 b) {
    if ((out[b] != BVH_INVALID_NODE && key[b] < key[a]) || out[a] == BVH_INVALID_NODE) {
        bvh_u32 out_a = out[a];
        bvh_f32 key_a = key[a];
        bvh_u32 approx_a = approx[a];
        out[a] = out[b];
        key[a] = key[b];
        approx[a] = approx[b];
        out[b] = out_a;
        key[b] = key_a;
        approx[b] = approx_a;
    }
}

/* The 5-exchange network CE(0,2) CE(1,3) CE(0,1) CE(2,3) CE(1,2) (§6.3). It is not a stable
 * sort in general; it is reproduced exactly, ties included. */
BVH_FN void bvh_sort_children(bvh_u32 out[4], bvh_f32 key[4], bvh_u32 approx[4]) {
    bvh_sort_exchange(out, key, approx, 0u, 2u);
    bvh_sort_exchange(out, key, approx, 1u, 3u);
    bvh_sort_exchange(out, key, approx, 0u, 1u);
    bvh_sort_exchange(out, key, approx, 2u, 3u);
    bvh_sort_exchange(out, key, approx, 1u, 2u);
}

#endif /* BVH_BOX_TEST_H */
