/*
 * bvh_lod_reference.h: the LOD test of image_bvh_intersect_ray_lod, in its reference form, one
 * box child at a time (docs/instruction.md §14), after Ikeda, Kulkarni and Harada,
 * "Multi-Resolution Geometric Representation using Bounding Volume Hierarchy for Ray Tracing",
 * AMD TR 22-02-f322 (2022), §2.2 and Listing 1.
 *
 * This is the one definition of the rule: the reference box node (bvh_intersect_reference.h)
 * and both tuned box paths (bvh_box_slots.h, bvh_box32_path.h) call bvh_lod_child_word, so an
 * acceptance rule changed here changes every backend alike. Its inputs are the child's box,
 * its slab test (bvh_box_reference.h), its emissive bit and the two LOD operands; its output is
 * the child's approx word (bvh_approx_word_reference.h).
 */
#ifndef BVH_LOD_REFERENCE_H
#define BVH_LOD_REFERENCE_H

#include "bvh_approx_word_reference.h"
#include "bvh_lod_policy_reference.h"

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
BVH_FN bvh_u32 bvh_lod_size_test(const BvhRay* ray, const BvhAabb* box, const BvhLodOperands* lod) {
    bvh_f32 diagonal = bvh_lod_box_diagonal(box);
    bvh_f32 centre_distance = bvh_lod_centre_distance(ray, box);
    return bvh_lod_diagonal_below(diagonal, centre_distance,
                                  bvh_lod_cone_diameter(centre_distance, lod));
}

/*
 * The accept rule (docs/instruction.md §14): a child is a proxy hit only when it is hit, its
 * subtree holds no emissive triangle (area lights are never approximated, paper §2.2), the ray
 * origin is outside its AABB (t_enter > 0, so a proxy is never a self-hit), and the size test
 * of the operands' acceptance policy holds (bvh_lod_policy_reference.h; `paper`, the default,
 * is bvh_lod_size_test).
 */
BVH_FN bvh_u32 bvh_lod_accept(const BvhRay* ray, const BvhAabb* box, const BvhSlabHit* slab,
                              bvh_u32 emissive, const BvhLodOperands* lod) {
    if (!slab->hit || emissive || !(slab->t_enter > 0.0f)) return 0u;
    return bvh_lod_policy_size_test(ray, box, slab, lod);
}

/*
 * The approx word of a child whose result is valid: accept, entry axis and dist29(t0). The
 * instruction leaves 0 beside an INVALID result. Under `coverage` (docs/lod_policies.md §6) an
 * accepted child is drawn against the coverage byte of its entry axis (the face the ray enters
 * through): drawn in, it is the proxy hit as under `paper`; drawn out, with miss=pass the word
 * is accept = 1 with axis 3, a pass (an accepted child always has its entry axis 0..2, since
 * t_enter > 0): the ray neither hits nor descends; with miss=descend it is accept = 0 with
 * axis 3 and dist29(t0) > 0, a descent the shader pushes as any other child, marked (a child
 * holding the origin has t0 = 0) so that the timing model sees the coverage read.
 */
BVH_FN bvh_u32 bvh_lod_child_word(const BvhNodeMemory* memory, bvh_u32 child, const BvhRay* ray,
                                  const BvhAabb* box, const BvhSlabHit* slab, bvh_u32 emissive,
                                  const BvhLodOperands* lod) {
    bvh_u32 accept = bvh_lod_accept(ray, box, slab, emissive, lod);
    bvh_u32 axis = bvh_box_entry_axis(slab);
    if (accept && (lod->policy & BVH_LOD_POLICY_ID_MASK) == BVH_LOD_POLICY_COVERAGE) {
        bvh_u32 coverage = bvh_lod_child_coverage(memory, child) >> (8u * axis);
        if (!bvh_lod_coverage_draw(lod->random, child, coverage)) {
            axis = 3u;
            if (lod->policy & BVH_LOD_POLICY_OPTION) accept = 0u;
        }
    }
    return bvh_approx_word(accept, axis, slab->t0);
}

#endif /* BVH_LOD_REFERENCE_H */
