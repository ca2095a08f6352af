/*
 * bvh_operands.h: the instruction's ray operands and their VGPR encodings.
 *
 * Source: docs/instruction.md §2 (A16 = 0, 11 VGPRs for the 32-bit
 * pointer form, 12 for bvh64) and §2.2 (A16 = 1 on RDNA2: dense fp16 packing, 8 or 9 VGPRs):
 *
 *   VGPR   bvh (A16=0)     bvh (A16=1, RDNA2)
 *   0      node_pointer    node_pointer
 *   1      ray_extent      ray_extent
 *   2..4   ray_origin.xyz  ray_origin.xyz
 *   5..7   ray_dir.xyz     {dir.x lo, dir.y hi}, {dir.z lo, inv.x hi}, {inv.y lo, inv.z hi}
 *   8..10  ray_inv_dir.xyz -
 *
 * bvh64 inserts node_pointer[63:32] at VGPR 1 and shifts the rest by one.
 */
#ifndef BVH_OPERANDS_H
#define BVH_OPERANDS_H

#include "bvh_platform.h"

#define BVH_VGPRS 11u
#define BVH_VGPRS_A16 8u
#define BVH64_VGPRS 12u
#define BVH64_VGPRS_A16 9u

typedef struct BvhRay {
    bvh_f32 origin[3];
    bvh_f32 dir[3];
    bvh_f32 inv_dir[3]; /* used as given: the hardware never computes it (§6.2) */
    bvh_f32 extent;     /* the ray is the segment [0, extent]; there is no t_min */
} BvhRay;

/* The approxParams operands of image_bvh_intersect_ray_lod (docs/instruction.md §14): the cone,
 * and the acceptance policy with its inputs (docs/lod_policies.md). All zero beyond the cone is
 * the paper's rule. */
typedef struct BvhLodOperands {
    bvh_f32 tan_half_angle; /* lod_tan = tan(theta_r), theta the cone's half-angle */
    bvh_f32 width;          /* lod_width = w_r, the cone's radius at the ray origin */
    bvh_u32 policy;         /* BVH_LOD_POLICY_* id in bits 3..0, its options above */
    bvh_f32 param;          /* the policy's real parameter (dither: the spread s) */
    bvh_u32 random;         /* the ray's random value (dither, coverage) */
} BvhLodOperands;

/* Decodes VGPRs 1.. of the A16 = 0 form (`v` points at ray_extent). */
BVH_FN BvhRay bvh_ray_from_vgprs(const bvh_u32* v) {
    BvhRay ray;
    bvh_u32 i;
    ray.extent = bvh_as_f32(v[0]);
    for (i = 0u; i < 3u; ++i) {
        ray.origin[i] = bvh_as_f32(v[1u + i]);
        ray.dir[i] = bvh_as_f32(v[4u + i]);
        ray.inv_dir[i] = bvh_as_f32(v[7u + i]);
    }
    return ray;
}

/* Decodes VGPRs 1.. of the RDNA2 A16 = 1 form (`v` points at ray_extent): six halves packed
 * densely into three VGPRs, widened exactly (§2.2, §10: "the f16 dir and inv_dir are widened
 * exactly"). */
BVH_FN BvhRay bvh_ray_from_vgprs_a16(const bvh_u32* v) {
    BvhRay ray;
    bvh_u32 halves[6];
    bvh_u32 i;
    ray.extent = bvh_as_f32(v[0]);
    for (i = 0u; i < 3u; ++i) ray.origin[i] = bvh_as_f32(v[1u + i]);
    for (i = 0u; i < 6u; ++i) halves[i] = (v[4u + i / 2u] >> (16u * (i % 2u))) & 0xffffu;
    for (i = 0u; i < 3u; ++i) {
        ray.dir[i] = bvh_half_to_f32(halves[i]);
        ray.inv_dir[i] = bvh_half_to_f32(halves[3u + i]);
    }
    return ray;
}

/* The inverse of bvh_ray_from_vgprs, for building operands (A16 = 0). */
BVH_FN void bvh_ray_to_vgprs(const BvhRay* ray, bvh_u32* v) {
    bvh_u32 i;
    v[0] = bvh_as_u32(ray->extent);
    for (i = 0u; i < 3u; ++i) {
        v[1u + i] = bvh_as_u32(ray->origin[i]);
        v[4u + i] = bvh_as_u32(ray->dir[i]);
        v[7u + i] = bvh_as_u32(ray->inv_dir[i]);
    }
}

#endif /* BVH_OPERANDS_H */
