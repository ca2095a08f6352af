// The box32 lane tests (box_lanes_cases.h) on the AVX2 clone (isa_model/core/bvh_x86_clones.h),
// whatever clone the CPU would dispatch to (inlined whole: flatten); skipped on a CPU without
// AVX2.
#define BVH_INLINE_VECTOR_PATH
#define BOX_LANES_SUITE BoxLanesAvx2
#if defined(__x86_64__) && defined(__GNUC__)
#define BOX_LANES_TARGET __attribute__((target("avx2"), flatten))
#define BOX_LANES_HOST_HAS __builtin_cpu_supports("avx2")
#else
#define BOX_LANES_TARGET
#define BOX_LANES_HOST_HAS false
#endif
#include "box_lanes_cases.h"
