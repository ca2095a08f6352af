/*
 * bvh_platform.h: the portability layer of the shared instruction core.
 *
 * Every file in isa_model/core/ is written in the common subset of C99, C++20 and OpenCL C 1.2
 * (no templates, no std::, no bool, fixed-width fields), so that the C++ model, the C++
 * traversal and the OpenCL kernels compile the very same semantics (the way Mesa radv's bvh.h
 * serves C and GLSL, and pbrt's PBRT_CPU_GPU serves host and device). This file and, for the
 * four-lane vectors of the tuned box32 path, bvh_vector4.h are the only places where the three
 * dialects differ.
 *
 * Floating point: the core must be compiled without contraction (-ffp-contract=off on the
 * host, FP_CONTRACT OFF below for kernels) and without fast-math, so that each written fp32
 * operation is one IEEE-754 operation rounded to nearest even on both backends.
 */
#ifndef BVH_PLATFORM_H
#define BVH_PLATFORM_H

#ifdef __OPENCL_VERSION__
#pragma OPENCL FP_CONTRACT OFF
typedef uint bvh_u32;
typedef int bvh_i32;
typedef ulong bvh_u64;
typedef float bvh_f32;
#define BVH_FN static inline
#define BVH_FN_OUTLINED static
/* The traversal loop's body, inlined into the loop: PoCL's compiler otherwise keeps it out of
 * line, a call per node with the ray's state passed through memory. */
#define BVH_FN_LOOP_BODY static inline __attribute__((always_inline))
#define BVH_GLOBAL __global
/* Prefetch the 64-byte line at `words` (a hint; no effect on any result). OpenCL's prefetch()
 * is only a hint, and PoCL compiles it to no instruction, so a Clang-based compiler (PoCL's
 * among them) takes Clang's builtin, which emits the CPU's prefetch (docs/traversal.md §1). */
#if defined(__clang__) && defined(__has_builtin)
#if __has_builtin(__builtin_prefetch)
#define BVH_PREFETCH_LINE(words) __builtin_prefetch(words)
#endif
#endif
#ifndef BVH_PREFETCH_LINE
#define BVH_PREFETCH_LINE(words) prefetch(words, 16)
#endif
#define bvh_as_u32(f) as_uint(f)
#define bvh_as_f32(u) as_float(u)
#define bvh_sqrt(x)                                  \
    sqrt(x) /* correctly rounded: kernels build with \
               -cl-fp32-correctly-rounded-divide-sqrt */
/* A compile-time check that works in OpenCL C 1.2, which has no static_assert. */
#define BVH_STATIC_ASSERT(cond, name) typedef char bvh_static_assert_##name[(cond) ? 1 : -1]
#define BVH_OFFSETOF(type, member) __builtin_offsetof(type, member)
#else
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
typedef uint32_t bvh_u32;
typedef int32_t bvh_i32;
typedef uint64_t bvh_u64;
typedef float bvh_f32;
#define BVH_FN static inline
/* The cpu backend's loops are flattened (traversal/src/cpu_backend.cpp). */
#define BVH_FN_LOOP_BODY static inline
/* The box and triangle tests are large: kept out of line on the host so that every caller
 * (one traversal loop per thread) gets the same, well-scheduled code. */
#define BVH_FN_OUTLINED static __attribute__((noinline))
#define BVH_GLOBAL
#define BVH_PREFETCH_LINE(words) __builtin_prefetch(words)
#define BVH_STATIC_ASSERT(cond, name) typedef char bvh_static_assert_##name[(cond) ? 1 : -1]
#define BVH_OFFSETOF(type, member) offsetof(type, member)
BVH_FN bvh_u32 bvh_as_u32(bvh_f32 f) {
    bvh_u32 u;
    memcpy(&u, &f, sizeof u);
    return u;
}
BVH_FN bvh_f32 bvh_as_f32(bvh_u32 u) {
    bvh_f32 f;
    memcpy(&f, &u, sizeof f);
    return f;
}
BVH_FN bvh_f32 bvh_sqrt(bvh_f32 x) {
    return sqrtf(x);
} /* IEEE: correctly rounded */
#endif

BVH_STATIC_ASSERT(sizeof(bvh_u32) == 4, u32_is_32_bits);
BVH_STATIC_ASSERT(sizeof(bvh_f32) == 4, f32_is_32_bits);
BVH_STATIC_ASSERT(sizeof(bvh_u64) == 8, u64_is_64_bits);

#define BVH_F32_POS_INF 0x7f800000u
#define BVH_F32_NEG_INF 0xff800000u
#define BVH_F32_ONE 0x3f800000u
#define BVH_F32_SIGN 0x80000000u

/* x != x is the NaN test that needs no library and survives every dialect (no fast-math). */
BVH_FN bvh_i32 bvh_is_nan(bvh_f32 x) {
    return x != x;
}

/* Finite: neither NaN nor +-inf, tested on the bits so no library call is involved. */
BVH_FN bvh_i32 bvh_is_finite(bvh_f32 x) {
    return (bvh_as_u32(x) & 0x7f800000u) != 0x7f800000u;
}

/*
 * The bits of a result word. NaN payloads and signs differ between x86 SSE (default NaN
 * 0xFFC00000), LLVM's constant folding and other devices, and no AMD source documents the
 * hardware's; so every float result word that is NaN is written as the canonical quiet NaN
 * 0x7FC00000, which keeps the cpu and opencl backends bit-identical.
 */
#define BVH_F32_CANONICAL_NAN 0x7fc00000u
BVH_FN bvh_u32 bvh_result_bits(bvh_f32 x) {
    return x != x ? BVH_F32_CANONICAL_NAN : bvh_as_u32(x);
}

BVH_FN bvh_f32 bvh_pos_inf(void) {
    return bvh_as_f32(BVH_F32_POS_INF);
}
BVH_FN bvh_f32 bvh_neg_inf(void) {
    return bvh_as_f32(BVH_F32_NEG_INF);
}

/*
 * NaN-ignoring max and min: HLSL max/min as gpurt's emulation relies on (IEEE 754-2008
 * maxNum/minNum): a NaN operand is dropped, two NaNs give NaN.
 * Source: docs/instruction.md §6 ("HLSL max/min: NaN operand ignored").
 * Signed zeros are left open by maxNum and by C's fmaxf and OpenCL's fmax, so this core fixes
 * them for bit-exactness across backends: when a == b the second operand is returned. Hence
 * bvh_max(-0, +0) = +0, which is what the clamp t0 = max(tEnter, +0) needs (−0 becomes +0).
 */
BVH_FN bvh_f32 bvh_max(bvh_f32 a, bvh_f32 b) {
    /* Written as selects so compilers emit branch-free code; equivalent to "NaN a: b; NaN b:
     * a; else a > b ? a : b" (a NaN a fails a > b and yields b). */
    bvh_f32 larger = a > b ? a : b;
    return b != b ? a : larger;
}
BVH_FN bvh_f32 bvh_min(bvh_f32 a, bvh_f32 b) {
    bvh_f32 smaller = a < b ? a : b;
    return b != b ? a : smaller;
}

/*
 * Exact widening of an IEEE binary16 value to binary32 (every half is representable as a
 * float). Written on the bits so that both backends agree without cl_khr_fp16 or F16C.
 * Used by box16 nodes and by the A16 operand packing.
 */
BVH_FN bvh_f32 bvh_half_to_f32(bvh_u32 h) {
    bvh_u32 sign = (h & 0x8000u) << 16;
    bvh_u32 exponent = (h >> 10) & 0x1fu;
    bvh_u32 mantissa = h & 0x3ffu;
    if (exponent == 0x1fu) return bvh_as_f32(sign | 0x7f800000u | (mantissa << 13));
    if (exponent != 0u) return bvh_as_f32(sign | ((exponent + 112u) << 23) | (mantissa << 13));
    if (mantissa == 0u) return bvh_as_f32(sign);
    /* Subnormal half: normalise. value = mantissa * 2^-24. */
    exponent = 113u;
    while ((mantissa & 0x400u) == 0u) {
        mantissa <<= 1;
        exponent -= 1u;
    }
    return bvh_as_f32(sign | (exponent << 23) | ((mantissa & 0x3ffu) << 13));
}

#endif /* BVH_PLATFORM_H */
