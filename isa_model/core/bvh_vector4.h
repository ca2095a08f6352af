/*
 * bvh_vector4.h: four-lane vectors for the tuned box32 path (bvh_box_lanes.h, bvh_box32_path.h)
 * and the attribute that multi-versions it on x86-64 hosts. Nothing here defines a rule of the
 * instruction: the reference forms (bvh_*_reference.h) are scalar, and the lane tests check
 * that every lane gives their bits.
 */
#ifndef BVH_VECTOR4_H
#define BVH_VECTOR4_H

#include "bvh_platform.h"

#ifdef __OPENCL_VERSION__
#define BVH_FN_OUTLINED_VECTOR static
#else
/* The four-lane box32 path, also compiled for AVX-512 and AVX2 on x86-64 and chosen by what the
 * CPU has (GCC's function multi-versioning, resolved once at load time, bvh_x86_clones.h;
 * Clang 14 gives a static clone's resolver external linkage, so two files including the core
 * would clash at link time, and Clang builds take the portable clone): the EVEX and VEX forms
 * are the same IEEE operations per lane as SSE2's, so every clone gives the same bits; every
 * other target gets the portable clone. A caller
 * that is itself multi-versioned (the cpu backend's traversal loop) defines
 * BVH_INLINE_VECTOR_PATH to inline the path instead; BVH_NO_MULTIVERSION keeps the portable
 * build only (the tests of both). */
#include "bvh_x86_clones.h"
#if defined(BVH_INLINE_VECTOR_PATH)
#define BVH_FN_OUTLINED_VECTOR static inline __attribute__((always_inline))
#elif defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(BVH_NO_MULTIVERSION)
#define BVH_FN_OUTLINED_VECTOR static __attribute__((BVH_X86_CLONES))
#else
#define BVH_FN_OUTLINED_VECTOR BVH_FN_OUTLINED
#endif
#endif

/*
 * Four-lane vectors for the box node's four children: OpenCL C's float4 / int4 / uint4 and,
 * on the host, GCC and Clang vector extensions. Each lane operation is the IEEE-754 operation
 * of the scalar code (no contraction, no fast-math), so a vectorised test gives the scalar
 * test's bits in every lane. Lane masks are all ones (true) or zero, as comparisons return
 * them in both dialects. BVH_SHUFFLE4 takes lanes 0..3 from a and 4..7 from b; its lane
 * numbers must be literal digits.
 */
#ifdef __OPENCL_VERSION__
typedef float4 bvh_f32x4;
typedef int4 bvh_i32x4;
typedef uint4 bvh_u32x4;
#define BVH_LANE_0(a, b) (a).s0
#define BVH_LANE_1(a, b) (a).s1
#define BVH_LANE_2(a, b) (a).s2
#define BVH_LANE_3(a, b) (a).s3
#define BVH_LANE_4(a, b) (b).s0
#define BVH_LANE_5(a, b) (b).s1
#define BVH_LANE_6(a, b) (b).s2
#define BVH_LANE_7(a, b) (b).s3
#define BVH_SHUFFLE4(type, a, b, i, j, k, l) \
    ((type)(BVH_LANE_##i(a, b), BVH_LANE_##j(a, b), BVH_LANE_##k(a, b), BVH_LANE_##l(a, b)))
#define BVH_SELECT4(mask, a, b) select((b), (a), (mask))
#define BVH_LANE4(v, i) BVH_LANE_##i(v, v)
#define bvh_f32x4_splat(x) ((float4)(x))
#define bvh_i32x4_splat(x) ((int4)(x))
#define bvh_u32x4_splat(x) ((uint4)(x))
#define bvh_f32x4_load(words, word) vload4(0, (BVH_GLOBAL const float*)((words) + (word)))
#define bvh_u32x4_load(words, word) vload4(0, (words) + (word))
#define bvh_f32x4_store(v, out) vstore4((v), 0, (out))
#define bvh_u32x4_store(v, out) vstore4((v), 0, (out))
#define bvh_i32x4_store(v, out) vstore4((v), 0, (out))
#else
typedef bvh_f32 bvh_f32x4 __attribute__((vector_size(16)));
typedef bvh_i32 bvh_i32x4 __attribute__((vector_size(16)));
typedef bvh_u32 bvh_u32x4 __attribute__((vector_size(16)));
#define BVH_SHUFFLE4(type, a, b, i, j, k, l) __builtin_shufflevector((a), (b), i, j, k, l)
#define BVH_SELECT4(mask, a, b) ((mask) ? (a) : (b))
#define BVH_LANE4(v, i) (v)[i]
BVH_FN bvh_f32x4 bvh_f32x4_splat(bvh_f32 x) {
    bvh_f32x4 v = {x, x, x, x};
    return v;
}
BVH_FN bvh_i32x4 bvh_i32x4_splat(bvh_i32 x) {
    bvh_i32x4 v = {x, x, x, x};
    return v;
}
BVH_FN bvh_u32x4 bvh_u32x4_splat(bvh_u32 x) {
    bvh_u32x4 v = {x, x, x, x};
    return v;
}
BVH_FN bvh_f32x4 bvh_f32x4_load(const bvh_u32* words, bvh_u64 word) {
    bvh_f32x4 v;
    memcpy(&v, words + word, sizeof v);
    return v;
}
BVH_FN bvh_u32x4 bvh_u32x4_load(const bvh_u32* words, bvh_u64 word) {
    bvh_u32x4 v;
    memcpy(&v, words + word, sizeof v);
    return v;
}
BVH_FN void bvh_f32x4_store(bvh_f32x4 v, bvh_f32* out) {
    memcpy(out, &v, sizeof v);
}
BVH_FN void bvh_u32x4_store(bvh_u32x4 v, bvh_u32* out) {
    memcpy(out, &v, sizeof v);
}
BVH_FN void bvh_i32x4_store(bvh_i32x4 v, bvh_i32* out) {
    memcpy(out, &v, sizeof v);
}
#endif

/*
 * bvh_max and bvh_min in each lane of four, with the same selects. On an x86 host the first
 * select is one MAXPS / MINPS, whose definition is exactly "a > b ? a : b" / "a < b ? a : b",
 * NaN and zero operands included (Intel SDM, Vol. 2B: MAXPS, MINPS), where compilers emit a
 * compare and a blend for the select.
 */
#if !defined(__OPENCL_VERSION__) && defined(__SSE__)
#define BVH_LARGER4(a, b) __builtin_ia32_maxps((a), (b))
#define BVH_SMALLER4(a, b) __builtin_ia32_minps((a), (b))
#else
#define BVH_LARGER4(a, b) BVH_SELECT4((a) > (b), (a), (b))
#define BVH_SMALLER4(a, b) BVH_SELECT4((a) < (b), (a), (b))
#endif
BVH_FN bvh_f32x4 bvh_max4(bvh_f32x4 a, bvh_f32x4 b) {
    return BVH_SELECT4(b != b, a, BVH_LARGER4(a, b));
}
BVH_FN bvh_f32x4 bvh_min4(bvh_f32x4 a, bvh_f32x4 b) {
    return BVH_SELECT4(b != b, a, BVH_SMALLER4(a, b));
}

/* Bit i set when lane i of the mask is true (all ones): one MOVMSKPS on an x86 host. */
BVH_FN bvh_u32 bvh_lane_bits4(bvh_i32x4 mask) {
#if !defined(__OPENCL_VERSION__) && defined(__SSE__)
    return (bvh_u32)__builtin_ia32_movmskps((bvh_f32x4)mask);
#else
    return (BVH_LANE4(mask, 0) & 1) | (BVH_LANE4(mask, 1) & 2) | (BVH_LANE4(mask, 2) & 4) |
           (BVH_LANE4(mask, 3) & 8);
#endif
}

#endif /* BVH_VECTOR4_H */
