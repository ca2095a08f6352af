/*
 * bvh_triangle_reference.h: the ray/triangle test of a triangle node, in its reference form,
 * in two model variants. The instruction runs these functions as written (there is no tuned
 * form); bvh_intersect_reference.h composes them with the node fetch and the return modes.
 *
 * The instruction returns undivided numerators and the denominator; the shader divides and
 * filters t against its own interval (docs/instruction.md §7).
 *
 * 1. The default: gpurt's emulation fast_intersect_triangle (IntersectCommon.hlsl), the
 *    Moller-Trumbore form of docs/instruction.md §7, op for op.
 * 2. With the model option BVH_OPTION_WATERTIGHT (bvh_intersect_reference.h; in C++
 *    isa::TriangleTest::kWatertight): Woop, Benthin and Wald, "Watertight Ray/Triangle
 *    Intersection", JCGT 2(1), 2013, returning the same four words. AMD documents no
 *    watertightness (docs/instruction.md §7, §13 question 1); this variant lets a user measure
 *    what it changes.
 */
#ifndef BVH_TRIANGLE_REFERENCE_H
#define BVH_TRIANGLE_REFERENCE_H

#include "bvh_operands.h"

typedef struct BvhTriangleHit {
    bvh_f32 t_num;
    bvh_f32 t_den;
    bvh_f32 i_num; /* scaled barycentric of vertex b */
    bvh_f32 j_num; /* scaled barycentric of vertex c */
    bvh_u32 hit;
} BvhTriangleHit;

/* Component order of cross and dot is fixed here; the hardware's is unspecified
 * (docs/instruction.md §7). */
BVH_FN void bvh_cross(const bvh_f32 u[3], const bvh_f32 v[3], bvh_f32 out[3]) {
    out[0] = u[1] * v[2] - u[2] * v[1];
    out[1] = u[2] * v[0] - u[0] * v[2];
    out[2] = u[0] * v[1] - u[1] * v[0];
}
BVH_FN bvh_f32 bvh_dot(const bvh_f32 u[3], const bvh_f32 v[3]) {
    return (u[0] * v[0] + u[1] * v[1]) + u[2] * v[2];
}

/*
 * gpurt's emulation (docs/instruction.md §7):
 *   e1 = b - a ; e2 = c - a ; e3 = org - a ; s1 = dir x e2 ; s2 = e3 x e1
 *   t_num = e2 . s2 ; t_den = s1 . e1 ; i_num = e3 . s1 ; j_num = dir . s2
 *   miss = u < 0 || u > 1 || v < 0 || u + v > 1 || t < 0   (u, v, t the quotients by t_den)
 *   a miss returns t_num = +inf, t_den = 1 and leaves i_num, j_num as computed.
 * NaN quotients compare false, so a degenerate triangle (t_den = 0) can "hit" with t_den = 0;
 * the shader rejects its t = inf or NaN. ray_extent is not used (§7).
 */
BVH_FN BvhTriangleHit bvh_triangle_test_emulation(const BvhRay* ray, const bvh_f32 a[3],
                                                  const bvh_f32 b[3], const bvh_f32 c[3]) {
    BvhTriangleHit out;
    bvh_f32 e1[3], e2[3], e3[3], s1[3], s2[3];
    bvh_f32 u, v, t;
    bvh_u32 k;
    for (k = 0u; k < 3u; ++k) {
        e1[k] = b[k] - a[k];
        e2[k] = c[k] - a[k];
        e3[k] = ray->origin[k] - a[k];
    }
    bvh_cross(ray->dir, e2, s1);
    bvh_cross(e3, e1, s2);
    out.t_num = bvh_dot(e2, s2);
    out.t_den = bvh_dot(s1, e1);
    out.i_num = bvh_dot(e3, s1);
    out.j_num = bvh_dot(ray->dir, s2);
    u = out.i_num / out.t_den;
    v = out.j_num / out.t_den;
    t = out.t_num / out.t_den;
    out.hit = (u < 0.0f || u > 1.0f || v < 0.0f || u + v > 1.0f || t < 0.0f) ? 0u : 1u;
    if (!out.hit) {
        out.t_num = bvh_pos_inf();
        out.t_den = 1.0f;
    }
    return out;
}

BVH_FN bvh_f32 bvh_abs(bvh_f32 x) {
    return bvh_as_f32(bvh_as_u32(x) & 0x7fffffffu);
}

/*
 * Woop, Benthin, Wald 2013, section 3 (fp32 throughout; the paper's double-precision retry
 * for edge functions that are exactly zero is left out: a zero counts as inside for both
 * triangles that share the edge, so a ray can hit both, never neither):
 *   kz = the axis of largest |dir| (ties: lowest axis), kx = kz + 1, ky = kx + 1 (mod 3),
 *   kx and ky swapped when dir[kz] < 0 to keep the winding;
 *   Sx = dir[kx] / dir[kz], Sy = dir[ky] / dir[kz], Sz = 1 / dir[kz];
 *   A = a - org, ... ; Ax' = A[kx] - Sx A[kz], Ay' = A[ky] - Sy A[kz] (and so for B, C);
 *   U = Cx By - Cy Bx ; V = Ax Cy - Ay Cx ; W = Bx Ay - By Ax (weights of a, b, c);
 *   miss if some of U, V, W are < 0 and some are > 0, or det = U + V + W is 0;
 *   T = U Sz Az + V Sz Bz + W Sz Cz ; miss if t = T / det < 0.
 * Returned as the emulation's words: t_num = T, t_den = det, i_num = V, j_num = W. With the
 * kx/ky swap for dir[kz] < 0, det has the sign of the emulation's t_den = (dir x e2) . e1
 * (>= 0 for a ray against the right-hand normal of (a, b, c)), which the tests check.
 */
BVH_FN BvhTriangleHit bvh_triangle_test_watertight(const BvhRay* ray, const bvh_f32 a[3],
                                                   const bvh_f32 b[3], const bvh_f32 c[3]) {
    BvhTriangleHit out;
    bvh_u32 kz = 0u, kx, ky, swap;
    bvh_f32 sx, sy, sz, ax, ay, bx, by, cx, cy, az, bz, cz, u, v, w, det, t_scaled;
    if (bvh_abs(ray->dir[1]) > bvh_abs(ray->dir[kz])) kz = 1u;
    if (bvh_abs(ray->dir[2]) > bvh_abs(ray->dir[kz])) kz = 2u;
    kx = kz == 2u ? 0u : kz + 1u;
    ky = kx == 2u ? 0u : kx + 1u;
    if (ray->dir[kz] < 0.0f) {
        swap = kx;
        kx = ky;
        ky = swap;
    }
    sx = ray->dir[kx] / ray->dir[kz];
    sy = ray->dir[ky] / ray->dir[kz];
    sz = 1.0f / ray->dir[kz];
    az = a[kz] - ray->origin[kz];
    bz = b[kz] - ray->origin[kz];
    cz = c[kz] - ray->origin[kz];
    ax = (a[kx] - ray->origin[kx]) - sx * az;
    ay = (a[ky] - ray->origin[ky]) - sy * az;
    bx = (b[kx] - ray->origin[kx]) - sx * bz;
    by = (b[ky] - ray->origin[ky]) - sy * bz;
    cx = (c[kx] - ray->origin[kx]) - sx * cz;
    cy = (c[ky] - ray->origin[ky]) - sy * cz;
    u = cx * by - cy * bx;
    v = ax * cy - ay * cx;
    w = bx * ay - by * ax;
    det = (u + v) + w;
    t_scaled = (u * (sz * az) + v * (sz * bz)) + w * (sz * cz);
    out.hit = 1u;
    if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f)) out.hit = 0u;
    if (det == 0.0f || bvh_is_nan(det)) out.hit = 0u;
    if (out.hit && t_scaled / det < 0.0f) out.hit = 0u;
    out.t_num = t_scaled;
    out.t_den = det;
    out.i_num = v;
    out.j_num = w;
    if (!out.hit) {
        out.t_num = bvh_pos_inf();
        out.t_den = 1.0f;
    }
    return out;
}

/*
 * Barycentric swizzle (docs/instruction.md §7, "Return data"; gpurt SwizzleBarycentrics),
 * applied to hits and misses alike:
 *   w0 = t_den - i_num - j_num ; w1 = i_num ; w2 = j_num ; I = w[I_SRC] ; J = w[J_SRC]
 * with I_SRC, J_SRC the 2-bit fields of this triangle type's ID byte. A field value of 3 is
 * undefined in the emulation (§13 question 8); this model returns +0 for it.
 */
BVH_FN void bvh_swizzle_barycentrics(const BvhTriangleHit* hit, bvh_u32 id_byte, bvh_f32* i_out,
                                     bvh_f32* j_out) {
    bvh_f32 w[4];
    w[0] = (hit->t_den - hit->i_num) - hit->j_num;
    w[1] = hit->i_num;
    w[2] = hit->j_num;
    w[3] = 0.0f;
    *i_out = w[id_byte & 3u];
    *j_out = w[(id_byte >> 2) & 3u];
}

#endif /* BVH_TRIANGLE_REFERENCE_H */
