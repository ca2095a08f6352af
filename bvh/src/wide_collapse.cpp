// wide_collapse.cpp: see wide_collapse.h.
#include "wide_collapse.h"

#include "pair_nodes.h"

namespace bvhsim::bvh {

WideChildren collapse_widest(const BinaryBvh& bvh, const PairNodes& pairs,
                             const BinaryNodeRef& start) {
    WideChildren children;
    if (pairs.whole(start)) {  // a one-triangle (or one-pair) scene: the root box holds it
        children.node[children.count++] = start;
        return children;
    }
    // Each child's area, once (a triangle's or a pair's is -1: never opened).
    double areas[4];
    auto area_of = [&](const BinaryNodeRef& node) {
        return pairs.whole(node) ? -1.0 : bvh.bounds(node).half_area();
    };
    children.node[0] = bvh.left(start);
    children.node[1] = bvh.right(start);
    areas[0] = area_of(children.node[0]);
    areas[1] = area_of(children.node[1]);
    children.count = 2;
    while (children.count < 4) {
        int widest = -1;
        double widest_area = -1.0;
        for (int i = 0; i < children.count; ++i) {
            if (areas[i] > widest_area) {
                widest = i;
                widest_area = areas[i];
            }
        }
        if (widest < 0) break;
        const BinaryNodeRef opened = children.node[widest];
        for (int i = children.count; i > widest + 1; --i) {
            children.node[i] = children.node[i - 1];
            areas[i] = areas[i - 1];
        }
        children.node[widest] = bvh.left(opened);
        children.node[widest + 1] = bvh.right(opened);
        areas[widest] = area_of(children.node[widest]);
        areas[widest + 1] = area_of(children.node[widest + 1]);
        ++children.count;
    }
    return children;
}

DenseCollapse::DenseCollapse(const BinaryBvh& bvh, const PairNodes& pairs,
                             const std::function<double(const BinaryNodeRef&)>& box_cost)
    : m_bvh(bvh), m_pairs(pairs), m_box_cost(bvh.nodes.size(), 0.0) {
    if (bvh.nodes.empty()) return;
    // Post-order: a node's cost needs its descendants' (down to three levels).
    struct Visit {
        BinaryNodeRef node;
        bool children_done;
    };
    std::vector<Visit> stack = {{bvh.root(), false}};
    while (!stack.empty()) {
        const Visit visit = stack.back();
        stack.pop_back();
        if (pairs.whole(visit.node)) continue;
        if (!visit.children_done) {
            stack.push_back({visit.node, true});
            stack.push_back({bvh.right(visit.node), false});
            stack.push_back({bvh.left(visit.node), false});
            continue;
        }
        double below = 0.0;
        best_split(visit.node, 4, &below);
        m_box_cost[visit.node.index] = box_cost(visit.node) + below;
    }
}

double DenseCollapse::slot_cost(const BinaryNodeRef& node, int slots) const {
    if (m_pairs.whole(node)) return 0.0;
    const double as_box = m_box_cost[node.index];
    if (slots == 1) return as_box;
    double split = 0.0;
    best_split(node, slots, &split);
    return split < as_box ? split : as_box;
}

int DenseCollapse::best_split(const BinaryNodeRef& node, int slots, double* cost) const {
    const BinaryNodeRef left = m_bvh.left(node), right = m_bvh.right(node);
    int best = 1;
    double best_cost = 0.0;
    for (int left_slots = 1; left_slots < slots; ++left_slots) {
        const double c = slot_cost(left, left_slots) + slot_cost(right, slots - left_slots);
        if (left_slots == 1 || c < best_cost) {
            best = left_slots;
            best_cost = c;
        }
    }
    *cost = best_cost;
    return best;
}

void DenseCollapse::expand(const BinaryNodeRef& node, int slots, WideChildren& out) const {
    double split = 0.0;
    const bool open = !m_pairs.whole(node) && slots > 1;
    const int left_slots = open ? best_split(node, slots, &split) : 0;
    if (!open || !(split < m_box_cost[node.index])) {
        out.node[out.count++] = node;
        return;
    }
    expand(m_bvh.left(node), left_slots, out);
    expand(m_bvh.right(node), slots - left_slots, out);
}

WideChildren DenseCollapse::children(const BinaryNodeRef& start) const {
    WideChildren out;
    if (m_pairs.whole(start)) {
        out.node[out.count++] = start;
        return out;
    }
    double unused = 0.0;
    const int left_slots = best_split(start, 4, &unused);
    expand(m_bvh.left(start), left_slots, out);
    expand(m_bvh.right(start), 4 - left_slots, out);
    return out;
}

}  // namespace bvhsim::bvh
