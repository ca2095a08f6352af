// The box32 lane tests (box_lanes_cases.h) on the path the build dispatches to: the AVX2 clone
// on an x86-64 CPU that has AVX2, the portable one elsewhere.
#define BOX_LANES_SUITE BoxLanes
#include "box_lanes_cases.h"
