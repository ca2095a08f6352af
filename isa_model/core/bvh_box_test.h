/*
 * bvh_box_test.h: the ray/box test of a box node and the sort of its four results.
 *
 * Source: docs/instruction.md §6 (gpurt fast_intersect_bbox and
 * IntersectNodeBvh4, the emulation AMD uses when USE_HW_INTRINSIC == 0) and §6.3 (gpurt's
 * SORT macro, identical in AMD's Cycles kernels). Every operation is one fp32 operation,
 * rounded to nearest even, in the order written.
 */
#ifndef BVH_BOX_TEST_H
#define BVH_BOX_TEST_H

#include "bvh_operands.h"

/* 2^-24: box_grow counts units of 2^-24 of t1 (§6.2: "t1 * (1 + grow * 2^-24)"). */
#define BVH_BOX_GROW_UNIT 5.9604644775390625e-8f

/*
 * The four children of a box node, tested together. Bounds and results are stored by slot
 * (structure of arrays) so that compilers can run the four tests in one vector register:
 * the operations per child are exactly the ones written below, in that order, so the result
 * is the same on every backend whether or not it is vectorised.
 */
typedef struct BvhBoxBounds {
    bvh_f32 min[3][4]; /* min[axis][slot] */
    bvh_f32 max[3][4];
} BvhBoxBounds;

typedef struct BvhBoxHits {
    bvh_f32 near_t[3][4]; /* near-plane distance per axis and slot (for the entry axis) */
    bvh_f32 t_enter[4];   /* NaN-ignoring max of the three near-plane distances (unclamped) */
    bvh_f32 t_exit[4];    /* NaN-ignoring min of the three far-plane distances (unclamped) */
    bvh_f32 t0[4];        /* max(t_enter, +0), or +inf for a forced miss */
    bvh_f32 t1[4];        /* min(t_exit, ray_extent), or -inf for a forced miss */
    bvh_i32 hit[4];       /* t0 <= t1 * (1 + box_grow * 2^-24) */
} BvhBoxHits;

/*
 * The entry axis of slot i, for the LOD extension's face code (docs/instruction.md §14). It is
 * the axis whose near-plane distance equals t_enter, found with the same NaN-ignoring
 * comparisons as t_enter itself. Tie rule (an edge or a corner of the box): the lowest axis
 * wins, x before y before z, because a later axis replaces the current one only when strictly
 * greater. A ray that starts inside the box or on its surface (t_enter <= 0) has no entry
 * face: axis 3.
 */
BVH_FN bvh_u32 bvh_box_entry_axis(const BvhBoxHits* hits, bvh_u32 i) {
    bvh_u32 axis = 0u;
    bvh_f32 best = hits->near_t[0][i];
    bvh_u32 a;
    if (!(hits->t_enter[i] > 0.0f)) return 3u;
    for (a = 1u; a < 3u; ++a) {
        bvh_f32 near_a = hits->near_t[a][i];
        if ((bvh_is_nan(best) || near_a > best) && !bvh_is_nan(near_a)) {
            best = near_a;
            axis = a;
        }
    }
    return axis;
}

/*
 * The slab test of each child (§6.2):
 *   lo_a = (min_a - org_a) * inv_a ; hi_a = (max_a - org_a) * inv_a      sub, then mul
 *   near_a = inv_a >= 0 ? lo_a : hi_a ; far_a = inv_a >= 0 ? hi_a : lo_a  (-0 >= 0 holds)
 *   t_enter = max(max(near_x, near_y), near_z) ; t_exit = min(min(far_x, far_y), far_z)
 *   t0 = max(t_enter, 0) ; t1 = min(t_exit, ray_extent)
 *   NaN t_enter or t_exit (all three axes NaN) -> forced miss: t0 = +inf, t1 = -inf
 *   hit = t0 <= t1 * (1 + grow * 2^-24)                                  equality hits
 * An origin on a slab plane with a zero direction gives 0 * inf = NaN in that axis only,
 * which the NaN-ignoring max/min drop: a conservative hit.
 */
BVH_FN void bvh_box_test(const BvhRay* ray, const BvhBoxBounds* box, bvh_u32 box_grow,
                         BvhBoxHits* out) {
    bvh_f32 far_t[3][4];
    bvh_f32 grow_factor = 1.0f + (bvh_f32)box_grow * BVH_BOX_GROW_UNIT;
    bvh_u32 a, i;
    for (a = 0u; a < 3u; ++a) {
        bvh_f32 origin = ray->origin[a];
        bvh_f32 inv = ray->inv_dir[a];
        /* near = inv >= 0 ? lo : hi is the same as choosing the plane first, then one sub and
         * one mul: identical operations, and one select per axis instead of per child. */
        const bvh_f32* near_plane = inv >= 0.0f ? box->min[a] : box->max[a];
        const bvh_f32* far_plane = inv >= 0.0f ? box->max[a] : box->min[a];
        for (i = 0u; i < 4u; ++i) {
            out->near_t[a][i] = (near_plane[i] - origin) * inv;
            far_t[a][i] = (far_plane[i] - origin) * inv;
        }
    }
    for (i = 0u; i < 4u; ++i) {
        bvh_f32 t_enter = bvh_max(bvh_max(out->near_t[0][i], out->near_t[1][i]), out->near_t[2][i]);
        bvh_f32 t_exit = bvh_min(bvh_min(far_t[0][i], far_t[1][i]), far_t[2][i]);
        bvh_i32 forced_miss = bvh_is_nan(t_enter) || bvh_is_nan(t_exit);
        bvh_f32 t0 = bvh_max(t_enter, 0.0f);
        bvh_f32 t1 = bvh_min(t_exit, ray->extent);
        out->t_enter[i] = t_enter;
        out->t_exit[i] = t_exit;
        out->t0[i] = forced_miss ? bvh_pos_inf() : t0;
        out->t1[i] = forced_miss ? bvh_neg_inf() : t1;
        out->hit[i] = out->t0[i] <= out->t1[i] * grow_factor;
    }
}

/*
 * One compare-exchange of the sort network (§6.3): swap slots a and b (pointer, key and the
 * LOD word that travels with the pointer) when
 *   (out_b != INVALID && key_b < key_a) || out_a == INVALID.
 * The compare is strict, so equal keys never swap; INVALID results sink to the end.
 */
BVH_FN void bvh_sort_exchange(bvh_u32 out[4], bvh_f32 key[4], bvh_u32 approx[4], bvh_u32 a,
                              bvh_u32 b) {
    /* Selects rather than a branch: the swap decision is data-dependent and unpredictable. */
    bvh_i32 swap = (out[b] != BVH_INVALID_NODE && key[b] < key[a]) || out[a] == BVH_INVALID_NODE;
    bvh_u32 out_a = out[a], out_b = out[b], approx_a = approx[a], approx_b = approx[b];
    bvh_f32 key_a = key[a], key_b = key[b];
    out[a] = swap ? out_b : out_a;
    out[b] = swap ? out_a : out_b;
    key[a] = swap ? key_b : key_a;
    key[b] = swap ? key_a : key_b;
    approx[a] = swap ? approx_b : approx_a;
    approx[b] = swap ? approx_a : approx_b;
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

/*
 * The same test and sort with the four children in the four lanes of a vector: each lane
 * performs the operations of bvh_box_test and bvh_sort_exchange above, in the same order, so
 * the results are theirs bit for bit (the isa_model tests compare the two on random and
 * adversarial nodes). box32 nodes take this path; the scalar functions remain the reference
 * and serve box16 nodes.
 */
typedef struct BvhBoxPlanes {
    bvh_f32x4 min[3]; /* min[axis]: lane i = child i */
    bvh_f32x4 max[3];
} BvhBoxPlanes;

typedef struct BvhBoxHits4 {
    bvh_f32x4 near_t[3];
    bvh_f32x4 t_enter;
    bvh_f32x4 t0;
    bvh_i32x4 hit; /* all ones: hit */
} BvhBoxHits4;

/* One slab of four children: (plane - origin) * inv with the near (first) or far (second)
 * plane of each child chosen by the sign of inv, as in bvh_box_test. */
BVH_FN bvh_f32x4 bvh_slab4(bvh_f32 origin, bvh_f32 inv, bvh_f32x4 first, bvh_f32x4 second) {
    bvh_f32x4 inv4 = bvh_f32x4_splat(inv);
    bvh_i32x4 forward = inv4 >= bvh_f32x4_splat(0.0f);
    return (BVH_SELECT4(forward, first, second) - bvh_f32x4_splat(origin)) * inv4;
}

/* Written without loops over the axes, so that every compiler keeps the planes in registers. */
BVH_FN void bvh_box_test4(const BvhRay* ray, const BvhBoxPlanes* box, bvh_u32 box_grow,
                          BvhBoxHits4* out) {
    bvh_f32x4 far_x, far_y, far_z, t_exit, t1;
    bvh_i32x4 forced_miss;
    bvh_f32 grow_factor = 1.0f + (bvh_f32)box_grow * BVH_BOX_GROW_UNIT;
    out->near_t[0] = bvh_slab4(ray->origin[0], ray->inv_dir[0], box->min[0], box->max[0]);
    out->near_t[1] = bvh_slab4(ray->origin[1], ray->inv_dir[1], box->min[1], box->max[1]);
    out->near_t[2] = bvh_slab4(ray->origin[2], ray->inv_dir[2], box->min[2], box->max[2]);
    far_x = bvh_slab4(ray->origin[0], ray->inv_dir[0], box->max[0], box->min[0]);
    far_y = bvh_slab4(ray->origin[1], ray->inv_dir[1], box->max[1], box->min[1]);
    far_z = bvh_slab4(ray->origin[2], ray->inv_dir[2], box->max[2], box->min[2]);
    out->t_enter = bvh_max4(bvh_max4(out->near_t[0], out->near_t[1]), out->near_t[2]);
    t_exit = bvh_min4(bvh_min4(far_x, far_y), far_z);
    forced_miss = (out->t_enter != out->t_enter) | (t_exit != t_exit);
    out->t0 = BVH_SELECT4(forced_miss, bvh_f32x4_splat(bvh_pos_inf()),
                          bvh_max4(out->t_enter, bvh_f32x4_splat(0.0f)));
    t1 = BVH_SELECT4(forced_miss, bvh_f32x4_splat(bvh_neg_inf()),
                     bvh_min4(t_exit, bvh_f32x4_splat(ray->extent)));
    out->hit = out->t0 <= t1 * bvh_f32x4_splat(grow_factor);
}

/*
 * The network of bvh_sort_children, two exchanges at a time: CE(0,2) CE(1,3), then CE(0,1)
 * CE(2,3), then CE(1,2). `partner` holds each lane's partner in the exchange; the swap
 * decision of lane a (the lower slot) is copied to its partner b by `decision`. Without the
 * extension every approx word is zero and stays so: `with_approx` = 0 skips moving them.
 */
#define BVH_SORT_STAGE(p0, p1, p2, p3, d0, d1, d2, d3)                                             \
    do {                                                                                           \
        bvh_u32x4 partner_out = BVH_SHUFFLE4(bvh_u32x4, *out, *out, p0, p1, p2, p3);               \
        bvh_f32x4 partner_key = BVH_SHUFFLE4(bvh_f32x4, *key, *key, p0, p1, p2, p3);               \
        bvh_i32x4 swap_a = ((partner_out != invalid) & (partner_key < *key)) | (*out == invalid);  \
        bvh_i32x4 swap = BVH_SHUFFLE4(bvh_i32x4, swap_a, none, d0, d1, d2, d3);                    \
        *out = BVH_SELECT4(swap, partner_out, *out);                                               \
        *key = BVH_SELECT4(swap, partner_key, *key);                                               \
        if (with_approx)                                                                           \
            *approx = BVH_SELECT4(swap, BVH_SHUFFLE4(bvh_u32x4, *approx, *approx, p0, p1, p2, p3), \
                                  *approx);                                                        \
    } while (0)

BVH_FN void bvh_sort_children4(bvh_u32x4* out, bvh_f32x4* key, bvh_u32x4* approx,
                               bvh_i32 with_approx) {
    const bvh_u32x4 invalid = bvh_u32x4_splat(BVH_INVALID_NODE);
    const bvh_i32x4 none = bvh_i32x4_splat(0);
    BVH_SORT_STAGE(2, 3, 0, 1, 0, 1, 0, 1);
    BVH_SORT_STAGE(1, 0, 3, 2, 0, 0, 2, 2);
    BVH_SORT_STAGE(0, 2, 1, 3, 4, 1, 1, 4);
}
#undef BVH_SORT_STAGE

#endif /* BVH_BOX_TEST_H */
