// pair_nodes.cpp: see pair_nodes.h.
#include "pair_nodes.h"

namespace bvhsim::bvh {

PairNodes::PairNodes(const PlanInputs& in) {
    const BinaryBvh& bvh = *in.bvh;
    if (!in.format.triangle_pairs || bvh.nodes.empty()) return;
    m_code.assign(bvh.nodes.size(), 0);
    std::vector<BinaryNodeRef> stack = {bvh.root()};
    while (!stack.empty()) {
        const BinaryNodeRef node = stack.back();
        stack.pop_back();
        if (node.is_leaf()) continue;
        if (node.count > 2) {
            stack.push_back(bvh.right(node));
            stack.push_back(bvh.left(node));
            continue;
        }
        // The left triangle as type 0 when it fits so, else the right one (as the encoder paired
        // siblings in child order before pairs took one slot).
        const std::uint32_t left = node.first, right = node.first + 1;
        PairFit fit = can_pair(in, left, right);
        const bool left_first = fit.fits;
        if (!left_first) fit = can_pair(in, right, left);
        if (!fit.fits) continue;
        m_code[node.index] = static_cast<std::uint8_t>(
            1 + (left_first ? 1 : 0) + 2 * fit.first_rotation + 8 * fit.second_rotation);
    }
}

PairFit PairNodes::fit(const BinaryNodeRef& node, bool* left_first) const {
    const int code = m_code[node.index] - 1;
    *left_first = (code & 1) != 0;
    return {true, (code >> 1) & 3, (code >> 3) & 3};
}

}  // namespace bvhsim::bvh
