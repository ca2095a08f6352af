/*
 * bvh_approx_word_reference.h: the result packing of image_bvh_intersect_ray_lod, in its
 * reference form: the approx word the extension returns beside each valid box result
 * (docs/instruction.md §14; Ikeda, Kulkarni and Harada, "Multi-Resolution Geometric
 * Representation using Bounding Volume Hierarchy for Ray Tracing", AMD TR 22-02-f322 (2022),
 * §2.2 and Listing 1):
 *   bit 0      accept: the child's AABB is the hit (a proxy); traversal does not descend
 *   bits 2..1  entry axis (0 x, 1 y, 2 z; 3 = origin inside), face normal -sign(dir[a]) e_a
 *   bits 31..3 dist29: the child's clamped entry distance t0, coded in 29 bits
 * Whether a child is accepted is the LOD test's (bvh_lod_reference.h).
 */
#ifndef BVH_APPROX_WORD_REFERENCE_H
#define BVH_APPROX_WORD_REFERENCE_H

#include "bvh_box_reference.h"

#define BVH_APPROX_ACCEPT_BIT 0u
#define BVH_APPROX_AXIS_SHIFT 1u
#define BVH_APPROX_DIST_SHIFT 3u

/*
 * The entry axis: the axis whose near-plane distance equals t_enter, found with the same
 * NaN-ignoring comparisons as t_enter itself. Tie rule (an edge or a corner of the box): the
 * lowest axis wins, x before y before z, because a later axis replaces the current one only
 * when strictly greater. A ray that starts inside the box or on its surface (t_enter <= 0)
 * has no entry face: axis 3.
 */
BVH_FN bvh_u32 bvh_box_entry_axis(const BvhSlabHit* slab) {
    bvh_u32 axis = 0u;
    bvh_f32 best = slab->near_t[0];
    bvh_u32 a;
    if (!(slab->t_enter > 0.0f)) return 3u;
    for (a = 1u; a < 3u; ++a) {
        bvh_f32 near_a = slab->near_t[a];
        if ((bvh_is_nan(best) || near_a > best) && !bvh_is_nan(near_a)) {
            best = near_a;
            axis = a;
        }
    }
    return axis;
}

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

/* The word: dist29(t0) << 3 | axis << 1 | accept. */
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
/* A proxy hit: accepted with an entry face. */
BVH_FN bvh_u32 bvh_approx_proxy_hit(bvh_u32 word) {
    return bvh_approx_accepted(word) && bvh_approx_axis(word) != 3u;
}
/* The coverage proxy's pass (docs/lod_policies.md §6): accepted without an entry face. */
BVH_FN bvh_u32 bvh_approx_passed(bvh_u32 word) {
    return bvh_approx_accepted(word) && bvh_approx_axis(word) == 3u;
}
/* A child the coverage proxy drew (a hit, a pass, or a marked descent: axis 3 with a distance
 * above 0); meaningful under the coverage policy only. */
BVH_FN bvh_u32 bvh_approx_coverage_drawn(bvh_u32 word) {
    return bvh_approx_accepted(word) || (bvh_approx_axis(word) == 3u && (word >> 3) != 0u);
}
BVH_FN bvh_f32 bvh_approx_distance(bvh_u32 word) {
    return bvh_dist29_decode(word >> BVH_APPROX_DIST_SHIFT);
}

#endif /* BVH_APPROX_WORD_REFERENCE_H */
