#include "bvhsim/visits/visit_walk.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bvhsim::visits {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// A pushed child with what its parent's test said about it.
struct Pending {
    uint32_t node = BVH_INVALID_NODE;
    uint16_t depth = 0;
    uint8_t origin_inside = 0;
    float diagonal = 0.0f;
    float ratio = kNaN;
};

// The parent's view of one child slot.
struct ChildView {
    uint32_t pointer = BVH_INVALID_NODE;
    uint8_t origin_inside = 0;
    uint8_t emissive = 0;
    float diagonal = 0.0f, distance = 0.0f, ratio = kNaN;
};

float length3(const float v[3]) {
    return std::sqrt((v[0] * v[0] + v[1] * v[1]) + v[2] * v[2]);
}

// |d|, |c| and the size test's right-hand side in bvh_lod_size_test's fp32 order
// (isa_model/core/bvh_lod.h), so the ratio is below 1 exactly when the size test holds.
void measure_child(const BvhRay& ray, const BvhLodOperands& lod, const BvhBoxBounds& box,
                   uint32_t slot, ChildView& child) {
    float d[3], c[3];
    for (uint32_t a = 0; a < 3; ++a) {
        d[a] = box.max[a][slot] - box.min[a][slot];
        c[a] = (box.min[a][slot] + box.max[a][slot]) * 0.5f - ray.origin[a];
    }
    child.diagonal = length3(d);
    child.distance = length3(c);
    const float cone = (2.0f * child.distance) * lod.tan_half_angle + 2.0f * lod.width;
    child.ratio = cone > 0.0f ? child.diagonal / cone : std::numeric_limits<float>::infinity();
}

// What the box test says about each child of `node` (in node slot order).
void view_children(const WalkSetup& setup, uint32_t node, const BvhRay& ray,
                   const BvhLodOperands& lod, ChildView children[4]) {
    const uint32_t type = bvh_node_type(node);
    if (!bvh_node_in_bounds(&setup.memory, &setup.desc, node)) return;
    const uint64_t word = bvh_node_byte_offset(node) / 4u;
    BvhBoxBounds box;
    BvhBoxHits hits;
    bvh_load_child_boxes(&setup.memory, word, type, &box);
    bvh_box_test(&ray, &box, setup.desc.box_grow, &hits);
    const uint32_t mask =
        type == BVH_NODE_BOX32
            ? bvh_load_u32(setup.memory.words, word + BVH_BOX32_EMISSIVE_MASK_WORD) & 0xfu
            : 0xfu;
    for (uint32_t i = 0; i < 4; ++i) {
        children[i].pointer = bvh_load_u32(setup.memory.words, word + BVH_BOX32_CHILD_WORD + i);
        children[i].origin_inside = !(hits.t_enter[i] > 0.0f);
        children[i].emissive = (mask >> i) & 1u;
        measure_child(ray, lod, box, i, children[i]);
    }
}

const ChildView& find_child(const ChildView children[4], uint32_t pointer) {
    for (uint32_t i = 0; i < 3; ++i)
        if (children[i].pointer == pointer) return children[i];
    return children[3];
}

// bvh_stack_drop_oldest on the parallel stack.
void drop_oldest(Pending* stack, uint32_t& depth, BvhRayCounters& counters) {
    counters.stack_overflows += 1u;
    if (depth == 0u) return;
    for (uint32_t i = 1u; i < depth; ++i) stack[i - 1u] = stack[i];
    depth -= 1u;
}

}  // namespace

float root_box_diagonal(const BvhNodeMemory& memory, const BvhDescriptor& desc, uint32_t root) {
    if (!bvh_is_box_type(bvh_node_type(root)) || !bvh_node_in_bounds(&memory, &desc, root))
        return 0.0f;
    const uint64_t word = bvh_node_byte_offset(root) / 4u;
    BvhBoxBounds box;
    bvh_load_child_boxes(&memory, word, bvh_node_type(root), &box);
    float lo[3], hi[3];
    for (uint32_t a = 0; a < 3; ++a) lo[a] = hi[a] = kNaN;
    for (uint32_t i = 0; i < 4; ++i) {
        if (bvh_load_u32(memory.words, word + BVH_BOX32_CHILD_WORD + i) == BVH_INVALID_NODE)
            continue;
        for (uint32_t a = 0; a < 3; ++a) {
            lo[a] = std::isnan(lo[a]) ? box.min[a][i] : std::fmin(lo[a], box.min[a][i]);
            hi[a] = std::isnan(hi[a]) ? box.max[a][i] : std::fmax(hi[a], box.max[a][i]);
        }
    }
    float d[3];
    for (uint32_t a = 0; a < 3; ++a) d[a] = std::isnan(lo[a]) ? 0.0f : hi[a] - lo[a];
    return length3(d);
}

void walk_ray(const WalkSetup& setup, const BvhTraversalRay& query, RayWalk& out) {
    out.fetches.clear();
    out.proxies.clear();
    out.candidate_ratios.clear();
    Pending stack[BVH_TRAVERSAL_STACK_CAPACITY];
    uint32_t depth = 0u;
    const uint32_t stack_limit = std::min(setup.stack_limit, BVH_TRAVERSAL_STACK_CAPACITY);
    const bool lod_enabled = (query.flags & BVH_RAY_LOD) != 0u;
    const bool any_hit = (query.flags & BVH_RAY_ANY_HIT) != 0u;
    BvhRay ray = bvh_traversal_operands(&query);
    const BvhLodOperands lod{query.lod_tan, query.lod_width};
    BvhTraversalHit& hit = out.hit;
    BvhRayCounters& counters = out.counters;
    bvh_clear_traversal(&hit, &counters);
    Pending current{setup.root, 0, 1, setup.root_diagonal, kNaN};  // the root holds the origin
    bool done = false;
    while (current.node != BVH_INVALID_NODE && !done) {
        const uint32_t node = current.node, type = bvh_node_type(node);
        uint32_t result[4], approx[4];
        counters.iterations += 1u;
        const bool is_box = bvh_is_box_type(type);
        out.fetches.push_back({node, current.depth, static_cast<uint8_t>(is_box ? 1 : 0),
                               static_cast<uint8_t>(is_box ? current.origin_inside : 0),
                               current.diagonal});
        bvh_intersect(&setup.memory, &setup.desc, node, &ray, &lod, lod_enabled ? 1 : 0,
                      setup.model_options, result, approx);
        if (bvh_is_triangle_type(type)) {
            counters.tri_fetches += 1u;
            done = bvh_take_triangle_hit(&setup.memory, node, result, &ray, &hit) && any_hit;
        } else if (is_box) {
            counters.box_fetches += 1u;
            ChildView children[4];
            view_children(setup, node, ray, lod, children);
            if (lod_enabled)
                for (uint32_t i = 0; i < 4; ++i)
                    if (children[i].pointer != BVH_INVALID_NODE && !children[i].emissive &&
                        !children[i].origin_inside &&
                        (result[0] == children[i].pointer || result[1] == children[i].pointer ||
                         result[2] == children[i].pointer || result[3] == children[i].pointer))
                        out.candidate_ratios.push_back(children[i].ratio);
            const auto child_depth = static_cast<uint16_t>(current.depth + 1u);
            for (int slot = 3; slot >= 0 && !done; --slot) {
                if (result[slot] == BVH_INVALID_NODE) continue;
                const ChildView& child = find_child(children, result[slot]);
                if (bvh_approx_accepted(approx[slot])) {
                    counters.proxies += 1u;
                    out.proxies.push_back({result[slot], child_depth, child.diagonal,
                                           child.distance, child.ratio, current.ratio});
                    done = bvh_take_proxy_hit(result[slot], approx[slot], &ray, &hit) && any_hit;
                } else {
                    if (depth == stack_limit) drop_oldest(stack, depth, counters);
                    if (depth < stack_limit)
                        stack[depth++] = {result[slot], child_depth, child.origin_inside,
                                          child.diagonal, child.ratio};
                    if (depth > counters.stack_peak) counters.stack_peak = depth;
                }
            }
        }
        current = depth > 0u ? stack[--depth] : Pending{};
    }
}

}  // namespace bvhsim::visits
