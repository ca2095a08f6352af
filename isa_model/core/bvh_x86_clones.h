/*
 * bvh_x86_clones.h: the x86-64 clones of the host's vector paths (the box32 test, the cpu
 * backend's traversal loops), for GCC's and Clang's target_clones: each clone is resolved
 * once, at load time, from the CPU's CPUID bits and the vector state the operating system
 * saves (XCR0).
 *
 *   arch=x86-64-v4  AVX-512 F, BW, DQ and VL: the 128-bit operations of the four-lane test in
 *                   their EVEX forms, comparisons into mask registers and masked blends
 *   avx2            three-operand VEX forms, broadcasts and blends
 *   default         SSE2, every other x86-64 CPU
 *
 * Every clone performs the same IEEE-754 operations per lane, rounded to nearest even, with no
 * contraction (-ffp-contract=off): the EVEX and VEX forms of ADDPS, MULPS, MAXPS, MINPS and
 * CMPPS are defined by the same operation as the SSE forms (Intel SDM Vol. 2), so all clones
 * give the same bits, which the lane tests check clone by clone.
 */
#ifndef BVH_X86_CLONES_H
#define BVH_X86_CLONES_H

#define BVH_X86_CLONES target_clones("arch=x86-64-v4", "avx2", "default")

#endif /* BVH_X86_CLONES_H */
