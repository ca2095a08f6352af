/*
 * bvh_lod_policy_reference.h: the acceptance policies of image_bvh_intersect_ray_lod, in their
 * reference form (docs/lod_policies.md). The paper's size test (bvh_lod_reference.h, after
 * Ikeda, Kulkarni and Harada 2022, §2.2) is the policy `paper`; the others change only the
 * threshold the box diagonal is compared with, so every other part of the accept rule (hit,
 * no emitter, origin outside) and the approx word stay the paper's. The reference box node and
 * both tuned box paths reach these rules through bvh_lod_child_word only.
 *
 * approxParams (BvhLodOperands): `policy` bits 3..0 = the policy, bit 4 its option; `param` =
 * its real parameter; `random` = the ray's random value, drawn by the shader once per ray.
 *
 * `coverage` is the one policy that reads node data beyond the node: after the paper's test
 * accepts a child, the child's coverage byte of its entry face (the coverage table,
 * bvh_layout.h) decides whether the proxy is hit (bvh_lod_coverage_draw).
 */
#ifndef BVH_LOD_POLICY_REFERENCE_H
#define BVH_LOD_POLICY_REFERENCE_H

#include "bvh_box_reference.h"
#include "bvh_operands.h"

#define BVH_LOD_POLICY_PAPER 0u    /* the paper's test, unchanged */
#define BVH_LOD_POLICY_DITHER 1u   /* the threshold scaled per ray by 1 + s (2u - 1) */
#define BVH_LOD_POLICY_DISTANCE 2u /* the cone's width at the box's entry or exit distance */
#define BVH_LOD_POLICY_COVERAGE 3u /* the paper's test, then a draw against the face's coverage */
#define BVH_LOD_POLICY_COUNT 4u
#define BVH_LOD_POLICY_ID_MASK 0xfu
/* distance: 1 = at the exit distance, 0 = at the entry; coverage: 1 = a drawn-out proxy is
 * descended into (miss=descend), 0 = the ray passes it by (miss=pass) */
#define BVH_LOD_POLICY_OPTION 0x10u
#define BVH_LOD_POLICY_WORD_MASK 0x1fu

/* The box diagonal |d| = sqrt((d_x d_x + d_y d_y) + d_z d_z), d_a = max_a - min_a. */
BVH_FN bvh_f32 bvh_lod_box_diagonal(const BvhAabb* box) {
    bvh_f32 d[3];
    bvh_u32 a;
    for (a = 0u; a < 3u; ++a) d[a] = box->max[a] - box->min[a];
    return bvh_sqrt((d[0] * d[0] + d[1] * d[1]) + d[2] * d[2]);
}

/* |c|, c_a = (min_a + max_a) * 0.5 - org_a: the distance from the origin to the box centre. */
BVH_FN bvh_f32 bvh_lod_centre_distance(const BvhRay* ray, const BvhAabb* box) {
    bvh_f32 c[3];
    bvh_u32 a;
    for (a = 0u; a < 3u; ++a) c[a] = (box->min[a] + box->max[a]) * 0.5f - ray->origin[a];
    return bvh_sqrt((c[0] * c[0] + c[1] * c[1]) + c[2] * c[2]);
}

/* The cone's diameter at `distance` from the origin: (2 distance) lod_tan + 2 lod_width. */
BVH_FN bvh_f32 bvh_lod_cone_diameter(bvh_f32 distance, const BvhLodOperands* lod) {
    return (2.0f * distance) * lod->tan_half_angle + 2.0f * lod->width;
}

/* The comparison every policy ends with: accept only when both sides are finite and
 * diagonal < threshold (strict, so a zero cone never accepts, not even a point box). */
BVH_FN bvh_u32 bvh_lod_diagonal_below(bvh_f32 diagonal, bvh_f32 distance, bvh_f32 threshold) {
    if (!bvh_is_finite(diagonal) || !bvh_is_finite(distance) || !bvh_is_finite(threshold))
        return 0u;
    return diagonal < threshold ? 1u : 0u;
}

/* u in [0, 1): the top 24 bits of the ray's random value, exact in fp32. */
BVH_FN bvh_f32 bvh_lod_random_unit(bvh_u32 random) {
    return (bvh_f32)(random >> 8) * 0x1p-24f;
}

/*
 * dither (after Lloyd, Klehm and Stich, "Implementing Stochastic Levels of Detail with
 * Microsoft DirectX Raytracing", 2020): the paper's threshold times 1 + s (2u - 1), u the ray's
 * random unit, s = param in [0, 1]. The transition between two levels becomes noise whose mean
 * is the paper's level. s = 0 gives the factor 1 exactly (1 + 0 x = 1), so the paper's bits.
 */
BVH_FN bvh_f32 bvh_lod_dither_factor(const BvhLodOperands* lod) {
    return 1.0f + lod->param * (2.0f * bvh_lod_random_unit(lod->random) - 1.0f);
}

/* The far-plane distance t_exit = min_a far_a of the slab test's planes, NaN planes (0 inf)
 * ignored as the box test ignores them (docs/instruction.md §6). */
BVH_FN bvh_f32 bvh_lod_exit_distance(const BvhRay* ray, const BvhAabb* box) {
    bvh_f32 t_exit = bvh_pos_inf();
    bvh_u32 a;
    for (a = 0u; a < 3u; ++a) {
        bvh_f32 lo = (box->min[a] - ray->origin[a]) * ray->inv_dir[a];
        bvh_f32 hi = (box->max[a] - ray->origin[a]) * ray->inv_dir[a];
        bvh_f32 far_a = ray->inv_dir[a] >= 0.0f ? hi : lo;
        if (!bvh_is_nan(far_a) && far_a < t_exit) t_exit = far_a;
    }
    return t_exit;
}

/*
 * distance: the cone's width where the ray meets the box instead of at its centre: at the
 * entry distance t_enter |dir| (option 0: a box is accepted only when the cone already covers
 * it where the ray enters) or at the exit distance t_exit |dir| (option 1).
 */
BVH_FN bvh_f32 bvh_lod_ray_distance(const BvhRay* ray, const BvhAabb* box, const BvhSlabHit* slab,
                                    bvh_u32 policy) {
    bvh_f32 dir_length = bvh_sqrt((ray->dir[0] * ray->dir[0] + ray->dir[1] * ray->dir[1]) +
                                  ray->dir[2] * ray->dir[2]);
    bvh_f32 t = (policy & BVH_LOD_POLICY_OPTION) ? bvh_lod_exit_distance(ray, box) : slab->t_enter;
    return t * dir_length;
}

/* The size test of the operands' policy. The paper's: |d| < 2 |c| lod_tan + 2 lod_width (also
 * coverage's, whose draw follows). An unknown policy accepts nothing (the exact instruction). */
BVH_FN bvh_u32 bvh_lod_policy_size_test(const BvhRay* ray, const BvhAabb* box,
                                        const BvhSlabHit* slab, const BvhLodOperands* lod) {
    bvh_u32 id = lod->policy & BVH_LOD_POLICY_ID_MASK;
    bvh_f32 diagonal = bvh_lod_box_diagonal(box);
    bvh_f32 distance, threshold;
    if (id == BVH_LOD_POLICY_DISTANCE) {
        distance = bvh_lod_ray_distance(ray, box, slab, lod->policy);
        return bvh_lod_diagonal_below(diagonal, distance, bvh_lod_cone_diameter(distance, lod));
    }
    distance = bvh_lod_centre_distance(ray, box);
    threshold = bvh_lod_cone_diameter(distance, lod);
    if (id == BVH_LOD_POLICY_DITHER)
        threshold = threshold * bvh_lod_dither_factor(lod);
    else if (id != BVH_LOD_POLICY_PAPER && id != BVH_LOD_POLICY_COVERAGE)
        return 0u;
    return bvh_lod_diagonal_below(diagonal, distance, threshold);
}

/*
 * coverage: the per-test random value. The ray's random value (one per ray) mixed with the
 * child's pointer (murmur3's mix and finaliser), so one ray's draws at different children are
 * independent while the same ray at the same child always draws the same.
 */
BVH_FN bvh_u32 bvh_lod_coverage_random(bvh_u32 random, bvh_u32 child_pointer) {
    bvh_u32 h = random ^ 0x9e3779b9u;
    h ^= child_pointer * 0xcc9e2d51u;
    h = (h << 13) | (h >> 19);
    h = h * 5u + 0xe6546b64u;
    h ^= h >> 16;
    h *= 0x85ebca6bu;
    h ^= h >> 13;
    h *= 0xc2b2ae35u;
    return h ^ (h >> 16);
}

/*
 * coverage: the proxy is hit iff u < c / 255, u = (hash >> 8) 2^-24 in [0, 1) and c the
 * coverage byte, compared exactly in integers: (hash >> 8) 255 < c 2^24 (both sides below
 * 2^32). c = 0 never hits; c = 255 always hits (u < 1); otherwise with probability c / 255.
 */
BVH_FN bvh_u32 bvh_lod_coverage_draw(bvh_u32 random, bvh_u32 child_pointer, bvh_u32 coverage) {
    bvh_u32 u24 = bvh_lod_coverage_random(random, child_pointer) >> 8;
    return u24 * 255u < ((coverage & 0xffu) << 24) ? 1u : 0u;
}

/* The coverage entry of a child (bvh_layout.h): full on every axis where the memory has no
 * table or the entry lies outside it (a proxy then is the paper's opaque box). */
BVH_FN bvh_u32 bvh_lod_child_coverage(const BvhNodeMemory* memory, bvh_u32 child_pointer) {
    bvh_u64 word = bvh_coverage_entry_word(child_pointer);
    if (word >= memory->coverage_word_count) return 0x00ffffffu;
    return bvh_load_u32(memory->coverage, word);
}

#endif /* BVH_LOD_POLICY_REFERENCE_H */
