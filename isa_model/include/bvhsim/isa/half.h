// binary32 -> binary16 conversion for building operands and box16 nodes on the host. (The
// instruction itself only widens, exactly: bvh_half_to_f32 in the core.)
#pragma once

#include <cstdint>

namespace bvhsim::isa {

enum class HalfRounding {
    kNearestEven,  // IEEE default, for A16 operands
    kDown,         // toward -inf: box minima, as gpurt's CompressBBoxToUint3 (§5.2)
    kUp,           // toward +inf: box maxima
};

uint16_t float_to_half(float value, HalfRounding rounding);
float half_to_float(uint16_t half);

}  // namespace bvhsim::isa
