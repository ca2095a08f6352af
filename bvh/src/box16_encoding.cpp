// box16_encoding.cpp: see box16_encoding.h. Written on the bits (no F16C, no rounding-mode
// changes), so the result does not depend on the host's floating-point environment.
#include "bvhsim/bvh/box16_encoding.h"

#include <cmath>
#include <cstring>

#include "bvh_platform.h"

namespace bvhsim::bvh {

namespace {

constexpr std::uint16_t kHalfSign = 0x8000u;
constexpr std::uint16_t kHalfInfinity = 0x7c00u;
constexpr std::uint16_t kHalfNaN = 0x7e00u;
constexpr std::uint16_t kHalfMax = 0x7bffu;  // 65504

// The largest half magnitude not above `magnitude` (>= 0, not NaN): truncation of the
// mantissa, which is rounding toward zero.
std::uint16_t half_magnitude_toward_zero(float magnitude) {
    if (std::isinf(magnitude)) return kHalfInfinity;
    if (magnitude > 65504.0f) return kHalfMax;
    std::uint32_t bits;
    std::memcpy(&bits, &magnitude, 4);
    const int exponent = static_cast<int>(bits >> 23) - 127;
    if (exponent >= -14) {  // a normal half: keep the top 10 mantissa bits
        return static_cast<std::uint16_t>(((exponent + 15) << 10) | ((bits >> 13) & 0x3ffu));
    }
    // A subnormal half: magnitude = m * 2^-24 with m < 1024; the scaling by 2^24 is exact.
    return static_cast<std::uint16_t>(std::floor(magnitude * 16777216.0f));
}

// Whether the half `h` (a magnitude, no sign) is exactly `magnitude`.
bool half_is_exact(std::uint16_t h, float magnitude) {
    return bvh_half_to_f32(h) == magnitude;
}

}  // namespace

std::uint16_t half_round_down(float x) {
    if (std::isnan(x)) return kHalfNaN;
    if (!std::signbit(x)) return half_magnitude_toward_zero(x);
    // Negative: toward -inf is away from zero, one half step further when inexact (the step
    // after 65504 is infinity, the step after a subnormal may be the smallest normal).
    std::uint16_t h = half_magnitude_toward_zero(-x);
    if (!half_is_exact(h, -x)) ++h;
    return static_cast<std::uint16_t>(kHalfSign | h);
}

std::uint16_t half_round_up(float x) {
    if (std::isnan(x)) return kHalfNaN;
    // Up(x) = -Down(-x): the sign bit flips, the magnitude rule is the same.
    return static_cast<std::uint16_t>(half_round_down(-x) ^ kHalfSign);
}

HalfBox round_box_outward(const Aabb& box) {
    HalfBox out;
    for (int axis = 0; axis < 3; ++axis) {
        out.half[axis] = half_round_down(box.lo[axis]);
        out.half[3 + axis] = half_round_up(box.hi[axis]);
    }
    return out;
}

Aabb widen_half_box(const HalfBox& box) {
    Aabb out;
    for (int axis = 0; axis < 3; ++axis) {
        out.lo[axis] = bvh_half_to_f32(box.half[axis]);
        out.hi[axis] = bvh_half_to_f32(box.half[3 + axis]);
    }
    return out;
}

}  // namespace bvhsim::bvh
