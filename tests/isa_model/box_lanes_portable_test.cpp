// The box32 lane tests (box_lanes_cases.h) on the portable build of the vector path: without
// the AVX2 clone (bvh_platform.h), as a CPU without AVX2 and every non-x86 host runs it.
#define BVH_NO_MULTIVERSION
#define BOX_LANES_SUITE BoxLanesPortable
#include "box_lanes_cases.h"
