// Exact float -> half conversion with a chosen rounding: truncate the magnitude, then step
// one half-ulp outward when the rounding asks for it. Every half is exact in float, and every
// difference below is exact in double, so the decisions are exact.
#include "bvhsim/isa/half.h"

#include <cmath>
#include <cstring>

#include "bvh_platform.h"

namespace bvhsim::isa {
namespace {

constexpr uint16_t kHalfMaxFinite = 0x7bff;  // 65504
constexpr uint16_t kHalfInfinity = 0x7c00;

// The largest half magnitude not above |value| (value finite).
uint16_t truncate_magnitude(float magnitude) {
    uint32_t bits;
    std::memcpy(&bits, &magnitude, sizeof bits);
    const int exponent = static_cast<int>(bits >> 23) - 127;
    const uint32_t mantissa = (bits & 0x7fffffu) | 0x800000u;
    if (magnitude == 0.0f || (bits >> 23) == 0) return 0;  // zero and float subnormals
    if (exponent > 15) return kHalfMaxFinite;
    if (exponent >= -14)
        return static_cast<uint16_t>(((exponent + 15) << 10) | ((mantissa >> 13) & 0x3ff));
    const int shift = 13 + (-14 - exponent);  // half subnormal: units of 2^-24
    return shift >= 24 ? 0 : static_cast<uint16_t>(mantissa >> shift);
}

}  // namespace

float half_to_float(uint16_t half) {
    return bvh_half_to_f32(half);
}

uint16_t float_to_half(float value, HalfRounding rounding) {
    const uint16_t sign = std::signbit(value) ? 0x8000 : 0;
    if (std::isnan(value)) return sign | 0x7e00;
    if (std::isinf(value)) return sign | kHalfInfinity;
    const float magnitude = std::fabs(value);
    uint16_t low = truncate_magnitude(magnitude);
    const double below = magnitude - static_cast<double>(half_to_float(low));
    if (below == 0.0) return sign | low;
    const uint16_t high = static_cast<uint16_t>(low + 1);  // 0x7bff + 1 = infinity
    const bool away_from_zero = [&] {
        switch (rounding) {
            case HalfRounding::kUp:
                return sign == 0;
            case HalfRounding::kDown:
                return sign != 0;
            case HalfRounding::kNearestEven:
                break;
        }
        // Overflow threshold: values at or above 65520 round to infinity (IEEE 754 §4.3.1).
        if (high == kHalfInfinity) return magnitude >= 65520.0f;
        const double above = static_cast<double>(half_to_float(high)) - magnitude;
        return above < below || (above == below && (low & 1u));
    }();
    return sign | (away_from_zero ? high : low);
}

}  // namespace bvhsim::isa
