/*
 * bvh_lod.h: the level-of-detail extension of image_bvh_intersect_ray (docs/instruction.md §14),
 * after Ikeda, Kulkarni and Harada, "Multi-Resolution Geometric Representation using Bounding
 * Volume Hierarchy for Ray Tracing", AMD TR 22-02-f322 (2022), §2.2 and Listing 1
 * (the paper §2.2; docs/instruction.md §14).
 *
 * For each box child the extended instruction returns one word beside its result slot:
 *   bit 0      accept: the child's AABB is the hit (a proxy); traversal does not descend
 *   bits 2..1  entry axis (0 x, 1 y, 2 z; 3 = origin inside), face normal -sign(dir[a]) e_a
 *   bits 31..3 dist29: the child's clamped entry distance t0, coded in 29 bits
 */
#ifndef BVH_LOD_H
#define BVH_LOD_H

#include "bvh_box_test.h"

#define BVH_APPROX_ACCEPT_BIT 0u
#define BVH_APPROX_AXIS_SHIFT 1u
#define BVH_APPROX_DIST_SHIFT 3u

/*
 * dist29 codec. code(t) = bits(t) >> 2 for t >= +0 (-0 taken as +0); decode(c) = as_float(c
 * << 2). Dropping the two lowest mantissa bits of a non-negative float keeps the order of the
 * bit patterns, so the code is monotone; truncation rounds toward zero, so decode(code(t)) <=
 * t (a proxy is never reported behind its true entry); 0 and +inf have two zero low bits and
 * are exact. The error is below 4 ulp of t: relative < 2^-21 for normal t, absolute <= 3 *
 * 2^-149 for subnormal t. The largest code, +inf >> 2 = 0x1FE00000, fits 29 bits.
 */
BVH_FN bvh_u32 bvh_dist29_encode(bvh_f32 t) {
    bvh_u32 bits = bvh_as_u32(t);
    if (bits == BVH_F32_SIGN) bits = 0u;
    return bits >> 2;
}
BVH_FN bvh_f32 bvh_dist29_decode(bvh_u32 code) {
    return bvh_as_f32((code & 0x1fffffffu) << 2);
}

BVH_FN bvh_u32 bvh_approx_word(bvh_u32 accept, bvh_u32 axis, bvh_f32 t0) {
    return (bvh_dist29_encode(t0) << BVH_APPROX_DIST_SHIFT) |
           ((axis & 3u) << BVH_APPROX_AXIS_SHIFT) | (accept & 1u);
}
BVH_FN bvh_u32 bvh_approx_accepted(bvh_u32 word) {
    return word & 1u;
}
BVH_FN bvh_u32 bvh_approx_axis(bvh_u32 word) {
    return (word >> BVH_APPROX_AXIS_SHIFT) & 3u;
}
BVH_FN bvh_f32 bvh_approx_distance(bvh_u32 word) {
    return bvh_dist29_decode(word >> BVH_APPROX_DIST_SHIFT);
}

/*
 * The paper's size test (§2.2): the cone covers the child's bounding sphere when
 *   |d| < 2 |c| lod_tan + 2 lod_width
 * with d the AABB diagonal and c the vector from the ray origin to the AABB centre. Strict <,
 * so lod_tan = lod_width = 0 never accepts, not even a point box (|d| = 0).
 * Fixed fp32 order (both backends follow it):
 *   d_a = max_a - min_a ;  c_a = (min_a + max_a) * 0.5 - org_a
 *   |d| = sqrt((d_x d_x + d_y d_y) + d_z d_z) ;  |c| likewise
 *   rhs = (2 |c|) * lod_tan + 2 * lod_width
 * Overflow or NaN anywhere rejects: the test accepts only when |d|, |c| and rhs are all
 * finite (an infinite |c| would otherwise make an overflowed rhs accept every box).
 */
BVH_FN bvh_u32 bvh_lod_size_test(const BvhRay* ray, const bvh_f32 box_min[3],
                                 const bvh_f32 box_max[3], const BvhLodOperands* lod) {
    bvh_f32 d[3], c[3], diagonal, centre_distance, cone_diameter;
    bvh_u32 a;
    for (a = 0u; a < 3u; ++a) {
        d[a] = box_max[a] - box_min[a];
        c[a] = (box_min[a] + box_max[a]) * 0.5f - ray->origin[a];
    }
    diagonal = bvh_sqrt((d[0] * d[0] + d[1] * d[1]) + d[2] * d[2]);
    centre_distance = bvh_sqrt((c[0] * c[0] + c[1] * c[1]) + c[2] * c[2]);
    cone_diameter = (2.0f * centre_distance) * lod->tan_half_angle + 2.0f * lod->width;
    if (!bvh_is_finite(diagonal) || !bvh_is_finite(centre_distance) ||
        !bvh_is_finite(cone_diameter))
        return 0u;
    return diagonal < cone_diameter ? 1u : 0u;
}

/*
 * The accept rule (docs/instruction.md §14): a child is a proxy hit only when it is hit, its
 * subtree holds no emissive triangle (area lights are never approximated, paper §2.2), the ray
 * origin is outside its AABB (t_enter > 0, so a proxy is never a self-hit), and the size test
 * holds.
 */
BVH_FN bvh_u32 bvh_lod_accept(const BvhRay* ray, const BvhBoxHits* hits, bvh_u32 i,
                              const BvhBoxBounds* box, bvh_u32 emissive,
                              const BvhLodOperands* lod) {
    bvh_f32 box_min[3], box_max[3];
    bvh_u32 a;
    if (!hits->hit[i] || emissive || !(hits->t_enter[i] > 0.0f)) return 0u;
    for (a = 0u; a < 3u; ++a) {
        box_min[a] = box->min[a][i];
        box_max[a] = box->max[a][i];
    }
    return bvh_lod_size_test(ray, box_min, box_max, lod);
}

#endif /* BVH_LOD_H */
