// bvh_statistics.h: BVH quality figures measured on a node memory image (Embree's
// bvh_statistics.h reports the same kind: SAH cost, depth, bytes per primitive).
//
// SAH cost (MacDonald and Booth 1990, as Embree and tinybvh report it):
//   sum over box nodes  A(node) / A(root) * C_trav
// + sum over triangle leaves A(leaf) / A(root) * C_tri,
// with A = surface area, a box node's box = the union of its children's boxes, a leaf's box =
// the child box stored for it, and C_trav = C_tri = 1 by default (Embree's travCost and
// intCost defaults).
#pragma once

#include <cstdint>
#include <span>

namespace bvhsim::bvh {

struct SahConstants {
    double traversal = 1.0;  ///< C_trav: cost of visiting a box node
    double triangle = 1.0;   ///< C_tri: cost of testing one triangle
};

struct BvhStatistics {
    std::uint64_t box32_nodes = 0;
    std::uint64_t box16_nodes = 0;  ///< bvhsim builds none
    std::uint64_t triangle_nodes = 0;
    /// Depth of a triangle node = box nodes on its path from the root (a child of the root
    /// has depth 1).
    std::uint32_t max_depth = 0;
    double mean_leaf_depth = 0.0;
    double sah_cost = 0.0;
    std::uint64_t bytes = 0;
    double bytes_per_triangle = 0.0;
};

/// Walks the image from its root (assumed valid: run the validator first on untrusted ones).
BvhStatistics measure_bvh(std::span<const std::uint32_t> words, const SahConstants& sah = {});

}  // namespace bvhsim::bvh
