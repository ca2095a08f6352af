// node_image_encoder.h: a binary BVH -> the 4-wide node memory image of bvh_image.h.
//
// Collapse (as Embree's BVH4 builders and tinybvh's ConvertFrom do): a box node takes its
// binary node's two children and, while it has fewer than four, replaces the inner child of
// largest surface area by that child's two children, in place, so the children stay in BVH
// order and their triangle ranges partition the parent's range in order.
#pragma once

#include "bvhsim/bvh/binned_sah_builder.h"
#include "bvhsim/bvh/bvh_image.h"
#include "bvhsim/bvh/node_format.h"
#include "bvhsim/scene/scene.h"

namespace bvhsim::bvh {

/// Encodes `bvh` (built over `scene`'s triangles) into node memory, with the per-triangle
/// arrays in BVH order. Throws std::length_error when the image would not be addressable by
/// 32-bit node pointers (over 32 GiB). Subtrees are encoded on `threads` threads (0 = every
/// hardware thread); the image does not depend on it. `format` says which node types it writes
/// (node_format.h; the default is RADV's).
BvhImage encode_node_image(const BinaryBvh& bvh, const scene::Scene& scene, int threads = 0,
                           const NodeFormat& format = {});
/// The same, taking the binary's triangle order into the image instead of copying it (one
/// array less at the build's peak of memory); `bvh` is left without it.
BvhImage encode_node_image(BinaryBvh&& bvh, const scene::Scene& scene, int threads = 0,
                           const NodeFormat& format = {});

}  // namespace bvhsim::bvh
