// The box32 lane tests (box_lanes_cases.h) on the AVX-512 clone (x86-64-v4: AVX-512 F, BW, DQ
// and VL; isa_model/core/bvh_x86_clones.h), whatever clone the CPU would dispatch to; skipped on
// a CPU without them.
#define BVH_INLINE_VECTOR_PATH
#define BOX_LANES_SUITE BoxLanesAvx512
#if defined(__x86_64__) && defined(__GNUC__)
#define BOX_LANES_TARGET __attribute__((target("arch=x86-64-v4"), flatten))
#define BOX_LANES_HOST_HAS                                                      \
    (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") && \
     __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl"))
#else
#define BOX_LANES_TARGET
#define BOX_LANES_HOST_HAS false
#endif
#include "box_lanes_cases.h"
