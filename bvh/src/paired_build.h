// paired_build.h: the binary BVH for a format with triangle pairs (docs/bvh_formats.md): the
// scene's edge-sharing triangles are paired first, the binned SAH builds over the pairs (and
// the unpaired triangles), and each pair then becomes an inner node of its two triangles,
// which the 4-wide collapse takes whole: one child slot, one triangle node (pair_nodes.h).
#pragma once

#include <cstdint>
#include <vector>

#include "bvhsim/bvh/binned_sah_builder.h"
#include "bvhsim/scene/scene.h"

namespace bvhsim::bvh {

inline constexpr std::uint32_t kUnpaired = 0xffffffffu;

/// partner[t]: the triangle that t shares a paired node with, or kUnpaired. Pairs follow
/// triangle_pair_fit.h fit_pair (with rotations when `rotated`), found greedily in triangle
/// order; a triangle is in at most one pair.
std::vector<std::uint32_t> find_scene_pairs(const scene::Scene& scene, bool rotated);

/// build_scene_binned_sah, over the pairs of find_scene_pairs as single primitives.
BinaryBvh build_paired_binned_sah(const scene::Scene& scene, const BuildConfig& config);

}  // namespace bvhsim::bvh
