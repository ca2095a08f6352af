// bvh_statistics.h: BVH quality figures measured on a node memory image (Embree's
// bvh_statistics.h reports the same kind: SAH cost, depth, bytes per primitive).
//
// SAH cost (MacDonald and Booth 1990, as Embree and tinybvh report it):
//   sum over box nodes  A(node) / A(root) * C_trav
// + sum over triangle leaves A(leaf) / A(root) * C_tri,
// with A = surface area, a box node's box = the union of its children's boxes (as stored:
// box16 boxes decoded, so the fp16 rounding's larger boxes cost what they cost a ray), a leaf =
// one triangle child slot (a paired node's triangles are two leaves), its box = the child box
// stored for it, and C_trav = C_tri = 1 by default (Embree's travCost and intCost defaults).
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
    std::uint64_t box16_nodes = 0;
    std::uint64_t triangle_nodes = 0;  ///< 64 B triangle nodes, paired or not
    std::uint64_t paired_nodes = 0;    ///< triangle nodes holding two triangles
    std::uint64_t triangles = 0;       ///< triangle child slots (one per triangle)
    /// Depth of a triangle node = box nodes on its path from the root (a child of the root
    /// has depth 1).
    std::uint32_t max_depth = 0;
    double mean_leaf_depth = 0.0;
    double sah_cost = 0.0;
    std::uint64_t bytes = 0;          ///< the whole image
    std::uint64_t node_bytes = 0;     ///< box and triangle nodes
    std::uint64_t range_bytes = 0;    ///< the range-record table (bytes - node_bytes)
    double bytes_per_triangle = 0.0;  ///< node_bytes / triangles
    double range_bytes_per_triangle = 0.0;
};

/// Walks the image from its root (assumed valid: run the validator first on untrusted ones).
/// `range_table_offset` (BvhImage::range_table_offset, 0 = none) separates the nodes from the
/// range-record table.
BvhStatistics measure_bvh(std::span<const std::uint32_t> words, const SahConstants& sah = {},
                          std::uint64_t range_table_offset = 0);

}  // namespace bvhsim::bvh
