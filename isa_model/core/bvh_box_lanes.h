/*
 * bvh_box_lanes.h: the box test and the sort of a box32 node's four children in the four lanes
 * of a vector, a tuned form of bvh_box_reference.h (bvh_slab_test) and bvh_sort_reference.h
 * (docs/instruction.md §6). Each lane performs the reference's IEEE operations in the same
 * order, so the results are its bits on every output word: the lane tests of tests/isa_model
 * compare the two on random and adversarial nodes, in every clone the host can run
 * (bvh_vector4.h). box32 nodes take this path (bvh_box32_path.h); box16 nodes take
 * bvh_box_slots.h.
 */
#ifndef BVH_BOX_LANES_H
#define BVH_BOX_LANES_H

#include "bvh_box_reference.h"
#include "bvh_vector4.h"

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

/* One slab of four children: (plane - origin) * inv with the near (first) or far (second)
 * plane of each child chosen by the sign of inv, as bvh_slab_test chooses them. */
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
 * The network of bvh_sort_children_reference, two exchanges at a time: CE(0,2) CE(1,3), then
 * CE(0,1) CE(2,3), then CE(1,2). `partner` holds each lane's partner in the exchange; the swap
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

#endif /* BVH_BOX_LANES_H */
