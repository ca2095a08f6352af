// box16_encoding.h: fp32 boxes to the fp16 boxes of box16 nodes (isa_model/core/bvh_layout.h,
// BvhBox16Node), rounded outward as gpurt's CompressBBoxToUint3 rounds them (gpurt
// src/shadersClean/common/BoundingBox.hlsl): min toward -inf, max toward +inf, so the box the
// instruction decodes (bvh_half_to_f32, exact) contains the fp32 box. A coordinate beyond the
// largest half (65504) becomes -inf (a min) or +inf (a max); one that the rounding would move
// past it stays finite on the conservative side. NaN stays NaN.
#pragma once

#include <cstdint>

#include "bvhsim/bvh/aabb.h"

namespace bvhsim::bvh {

/// The largest binary16 value not above x (IEEE roundTowardNegative), as its bits.
std::uint16_t half_round_down(float x);
/// The smallest binary16 value not below x (IEEE roundTowardPositive), as its bits.
std::uint16_t half_round_up(float x);

/// A box's six halves in box16 order: min.x, min.y, min.z, max.x, max.y, max.z.
struct HalfBox {
    std::uint16_t half[6];
};

/// The outward-rounded fp16 box of `box`.
HalfBox round_box_outward(const Aabb& box);
/// The fp32 box the instruction decodes from `box` (exact widening).
Aabb widen_half_box(const HalfBox& box);

}  // namespace bvhsim::bvh
