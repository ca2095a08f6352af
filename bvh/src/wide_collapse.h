// wide_collapse.h: which binary nodes become a box node's (up to four) children.
//
// Widest (RADV's node count, as Embree's BVH4 builders and tinybvh's ConvertFrom collapse): a
// box node takes its binary node's two children and, while it has fewer than four, replaces
// the inner child of largest surface area by that child's two children, in place.
//
// Dense (docs/bvh_formats.md "Dense collapse"): the children that minimise the bytes of the
// box nodes below, found by dynamic programming over the binary tree as Ylitie, Karras and
// Laine's wide-BVH collapse ("Efficient Incoherent Ray Traversal on GPUs Through Compressed
// Wide BVHs", HPG 2017) minimises SAH cost; here each box node costs its own bytes (64 or
// 128) plus a surface-area term, so nodes fill up where the greedy leaves two-triangle boxes.
//
// Either way the children stay in BVH order and their triangle ranges partition the parent's,
// and a box takes a paired triangle node (pair_nodes.h) whole, as it takes a triangle.
#pragma once

#include <functional>
#include <vector>

#include "bvhsim/bvh/binned_sah_builder.h"

namespace bvhsim::bvh {

class PairNodes;

/// Up to four binary nodes that become one box node's children, in BVH order.
struct WideChildren {
    BinaryNodeRef node[4];
    int count = 0;
};

/// The widest-child collapse of `start`.
WideChildren collapse_widest(const BinaryBvh& bvh, const PairNodes& pairs,
                             const BinaryNodeRef& start);

/// The dense collapse: built once per BVH (a bottom-up pass), then asked per box node.
class DenseCollapse {
  public:
    /// `box_cost(node)`: what a box node over binary `node` costs (its bytes plus any area
    /// term); the pass calls it once per inner node, in post-order.
    DenseCollapse(const BinaryBvh& bvh, const PairNodes& pairs,
                  const std::function<double(const BinaryNodeRef&)>& box_cost);
    WideChildren children(const BinaryNodeRef& start) const;

  private:
    /// The least cost of subtree `node` as at most `slots` children of a box (its frontier's
    /// inner nodes become boxes): 0 for a triangle or a pair, the box's cost for one slot.
    double slot_cost(const BinaryNodeRef& node, int slots) const;
    /// Appends to `out` the frontier of `node` that reaches slot_cost(node, slots).
    void expand(const BinaryNodeRef& node, int slots, WideChildren& out) const;
    /// The best split of `slots` between `node`'s children: the left child's share.
    int best_split(const BinaryNodeRef& node, int slots, double* cost) const;

    const BinaryBvh& m_bvh;
    const PairNodes& m_pairs;
    std::vector<double> m_box_cost;  ///< per inner node: the subtree's cost as a box node
};

}  // namespace bvhsim::bvh
