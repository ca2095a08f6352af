// pair_nodes.h: which inner nodes of the binary BVH are paired triangle nodes: an inner node
// over two triangles that fit one triangle node (triangle_pair_fit.h). A box takes such a node
// whole, as one child slot whose pointer is type 1 (gpurt BuildQBVH.hlsl; docs/bvh_formats.md
// "Paired triangle nodes"). The paired build (paired_build.h) makes every pair it finds such a
// node; any other inner node over two triangles that fit is one too (gpurt's late pair
// compression of sibling leaves).
#pragma once

#include <cstdint>
#include <vector>

#include "node_writers.h"

namespace bvhsim::bvh {

class PairNodes {
  public:
    /// No pairs (a format without them).
    PairNodes() = default;
    /// The pairs of `in.bvh` under `in.format` (none when the format has no pairs).
    explicit PairNodes(const PlanInputs& in);

    /// Whether a box takes `node` whole, as one child: a triangle or a pair.
    bool whole(const BinaryNodeRef& node) const { return node.is_leaf() || is_pair(node); }
    bool is_pair(const BinaryNodeRef& node) const {
        return node.count == 2 && !m_code.empty() && m_code[node.index] != 0;
    }
    /// A pair's fit; `left_first`: its left triangle is type 0.
    PairFit fit(const BinaryNodeRef& node, bool* left_first) const;

  private:
    /// Per inner node: 0, or 1 + left_first + 2 first_rotation + 8 second_rotation.
    std::vector<std::uint8_t> m_code;
};

}  // namespace bvhsim::bvh
