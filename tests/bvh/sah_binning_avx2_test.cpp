// The binned SAH split (sah_binning_cases.h) on the AVX2 clone (isa_model/core/bvh_x86_clones.h),
// whatever clone the CPU would dispatch to (inlined whole: flatten); skipped on a CPU without
// AVX2.
#define SAH_BINNING_SUITE SahBinningAvx2
#if defined(__x86_64__) && defined(__GNUC__)
#define SAH_BINNING_TARGET __attribute__((target("avx2"), flatten))
#define SAH_BINNING_HOST_HAS __builtin_cpu_supports("avx2")
#else
#define SAH_BINNING_TARGET
#define SAH_BINNING_HOST_HAS false
#endif
#include "sah_binning_cases.h"
