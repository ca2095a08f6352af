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
 */
#ifndef BVH_LOD_POLICY_REFERENCE_H
#define BVH_LOD_POLICY_REFERENCE_H

#include "bvh_box_reference.h"
#include "bvh_operands.h"

#define BVH_LOD_POLICY_PAPER 0u    /* the paper's test, unchanged */
#define BVH_LOD_POLICY_DITHER 1u   /* the threshold scaled per ray by 1 + s (2u - 1) */
#define BVH_LOD_POLICY_DISTANCE 2u /* the cone's width at the box's entry or exit distance */
#define BVH_LOD_POLICY_COUNT 3u
#define BVH_LOD_POLICY_ID_MASK 0xfu
#define BVH_LOD_POLICY_OPTION 0x10u /* distance: 1 = at the exit distance, 0 = at the entry */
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

/* The size test of the operands' policy. The paper's: |d| < 2 |c| lod_tan + 2 lod_width. An
 * unknown policy accepts nothing (the exact instruction). */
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
    else if (id != BVH_LOD_POLICY_PAPER)
        return 0u;
    return bvh_lod_diagonal_below(diagonal, distance, threshold);
}

#endif /* BVH_LOD_POLICY_REFERENCE_H */
