// The binned SAH split (sah_binning_cases.h) on the AVX-512 clone (x86-64-v4: AVX-512 F, BW, DQ
// and VL; isa_model/core/bvh_x86_clones.h), whatever clone the CPU would dispatch to; skipped on
// a CPU without them.
#define SAH_BINNING_SUITE SahBinningAvx512
#if defined(__x86_64__) && defined(__GNUC__)
#define SAH_BINNING_TARGET __attribute__((target("arch=x86-64-v4"), flatten))
#define SAH_BINNING_HOST_HAS                                                    \
    (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") && \
     __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl"))
#else
#define SAH_BINNING_TARGET
#define SAH_BINNING_HOST_HAS false
#endif
#include "sah_binning_cases.h"
