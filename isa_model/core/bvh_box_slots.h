/*
 * bvh_box_slots.h: the box test and the sort of a box node's four children, four slots at a
 * time, a tuned form of bvh_box_reference.h and bvh_sort_reference.h (docs/instruction.md §6)
 * that box16 nodes take (box32 nodes take the vector lanes of bvh_box32_path.h). Bounds and
 * results are stored by slot (structure of arrays) so that compilers can run the four tests in
 * one vector register: the operations per child are the reference's, in its order, so the
 * result is its bits whether or not it is vectorised; tests/isa_model compares the two. The
 * builder's statistics and validator and the node-visit report read child boxes through
 * bvh_load_child_boxes.
 */
#ifndef BVH_BOX_SLOTS_H
#define BVH_BOX_SLOTS_H

#include "bvh_descriptor.h"
#include "bvh_lod_reference.h"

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

/* Slot i's box and slab test, as the reference rules take them (bvh_lod_reference.h). */
BVH_FN BvhAabb bvh_box_slot(const BvhBoxBounds* box, bvh_u32 i) {
    BvhAabb out;
    bvh_u32 a;
    for (a = 0u; a < 3u; ++a) {
        out.min[a] = box->min[a][i];
        out.max[a] = box->max[a][i];
    }
    return out;
}
BVH_FN BvhSlabHit bvh_box_slot_hit(const BvhBoxHits* hits, bvh_u32 i) {
    BvhSlabHit out;
    bvh_u32 a;
    for (a = 0u; a < 3u; ++a) out.near_t[a] = hits->near_t[a][i];
    out.t_enter = hits->t_enter[i];
    out.t0 = hits->t0[i];
    out.hit = hits->hit[i];
    return out;
}

/* bvh_slab_test (bvh_box_reference.h) of the four slots: the same operations per slot. */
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

/* bvh_compare_exchange_reference (bvh_sort_reference.h), written with selects. */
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

/* The network CE(0,2) CE(1,3) CE(0,1) CE(2,3) CE(1,2) of bvh_sort_children_reference. */
BVH_FN void bvh_sort_children(bvh_u32 out[4], bvh_f32 key[4], bvh_u32 approx[4]) {
    bvh_sort_exchange(out, key, approx, 0u, 2u);
    bvh_sort_exchange(out, key, approx, 1u, 3u);
    bvh_sort_exchange(out, key, approx, 0u, 1u);
    bvh_sort_exchange(out, key, approx, 2u, 3u);
    bvh_sort_exchange(out, key, approx, 1u, 2u);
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
 * A box node (docs/instruction.md §6), the four slots at once: the box node of
 * bvh_intersect_box_reference (bvh_intersect_reference.h), whose bits it gives. Four slab
 * tests, then the sort network when box_sort_en = 1 (Closest: the key is t0). With
 * box_sort_en = 0 the results stay in node order with holes, as in the emulation
 * (docs/instruction.md §13 question 4). The extension's approx word of each hit child travels with
 * its pointer through the sort. A box16 node has no emissive mask: the encoder writes a node whose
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
            BvhAabb child_box;
            BvhSlabHit slab;
            if (result[i] == BVH_INVALID_NODE) continue;
            child_box = bvh_box_slot(&box, i);
            slab = bvh_box_slot_hit(&hits, i);
            approx[i] = bvh_lod_child_word(memory, result[i], ray, &child_box, &slab,
                                           (emissive_mask >> i) & 1u, lod);
        }
    }
    if (desc->box_sort) bvh_sort_children(result, hits.t0, approx);
}

#endif /* BVH_BOX_SLOTS_H */
