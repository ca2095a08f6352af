#include "bvhsim/visits/ray_observation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bvhsim::visits {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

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
void view_children(const TraceSetup& setup, uint32_t node, const BvhRay& ray,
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
            : 0u;  // box16: no emitter below it, by construction (bvh_intersect_box)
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

// Traces the ray with the loop's events on, growing the buffers until everything fit.
void trace_observed(const TraceSetup& setup, const BvhTraversalRay& query, RayObservation& out) {
    const uint32_t stack_limit = std::min(setup.stack_limit, BVH_TRAVERSAL_STACK_CAPACITY);
    if (out.stream.empty()) out.stream.resize(1024);
    if (out.box_results.empty()) out.box_results.resize(4 * 512);
    if (out.accepted.empty()) out.accepted.resize(64);
    if (out.passed.empty()) out.passed.resize(64);
    for (;;) {
        BvhTraversalEvents events{
            out.box_results.data(), static_cast<uint32_t>(out.box_results.size() / 4),
            out.accepted.data(),    static_cast<uint32_t>(out.accepted.size()),
            out.passed.data(),      static_cast<uint32_t>(out.passed.size())};
        bvh_traverse_observed(&setup.memory, &setup.desc, setup.root, &query, setup.model_options,
                              stack_limit, out.stream.data(),
                              static_cast<uint32_t>(out.stream.size()), &events, &out.hit,
                              &out.counters);
        const BvhRayCounters& c = out.counters;
        if (c.iterations <= out.stream.size() && 4u * c.box_fetches <= out.box_results.size() &&
            c.proxies <= out.accepted.size() && c.proxy_passes <= out.passed.size())
            return;
        out.stream.resize(std::max<size_t>(out.stream.size(), c.iterations));
        out.box_results.resize(std::max<size_t>(out.box_results.size(), 4u * c.box_fetches));
        out.accepted.resize(std::max<size_t>(out.accepted.size(), c.proxies));
        out.passed.resize(std::max<size_t>(out.passed.size(), c.proxy_passes));
    }
}

// Records what a box node's test said about each child it hit, for the child's own fetch or
// acceptance, and the LOD test's candidates among them.
void note_children(const TraceSetup& setup, const BvhTraversalRay& query, uint32_t node,
                   const uint32_t result[4], const ChildFacts& parent, RayObservation& out) {
    const BvhRay ray = bvh_traversal_operands(&query);
    // The paper's size test: the candidates' ratios are the paper's, whatever the policy.
    const BvhLodOperands lod{query.lod_tan, query.lod_width, 0u, 0.0f, 0u};
    ChildView views[4];
    view_children(setup, node, ray, lod, views);
    for (uint32_t i = 0; i < 4; ++i) {
        if (result[i] == BVH_INVALID_NODE) continue;
        const ChildView& child = find_child(views, result[i]);
        out.children[result[i]] = {static_cast<uint16_t>(parent.depth + 1u),
                                   child.origin_inside,
                                   child.diagonal,
                                   child.distance,
                                   child.ratio,
                                   parent.ratio};
        if ((query.flags & BVH_RAY_LOD) && !child.emissive && !child.origin_inside) {
            out.candidate_ratios.push_back(child.ratio);
            out.candidate_depths.push_back(static_cast<uint16_t>(parent.depth + 1u));
        }
    }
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

void observe_ray(const TraceSetup& setup, const BvhTraversalRay& query, RayObservation& out) {
    out.fetches.clear();
    out.proxies.clear();
    out.candidate_ratios.clear();
    out.candidate_depths.clear();
    out.pass_depths.clear();
    out.children.clear();
    trace_observed(setup, query, out);
    // The root holds the origin by definition and has no size test of its own.
    out.children[setup.root] = {0, 1, setup.root_diagonal, 0.0f, kNaN, kNaN};
    uint32_t box_index = 0;
    uint16_t box_depth = 0;  // the last box node's: a coverage read follows its box node
    for (uint32_t k = 0; k < out.counters.iterations; ++k) {
        const uint32_t node = out.stream[k];
        if (bvh_node_type(node) == BVH_MEMORY_READ_TYPE) {
            out.fetches.push_back({node, box_depth, 0, 0, 0.0f, 1});
            continue;
        }
        const auto found = out.children.find(node);
        const ChildFacts facts = found != out.children.end() ? found->second : ChildFacts{};
        const bool is_box = bvh_is_box_type(bvh_node_type(node));
        out.fetches.push_back({node, facts.depth, static_cast<uint8_t>(is_box ? 1 : 0),
                               static_cast<uint8_t>(is_box ? facts.origin_inside : 0),
                               facts.diagonal});
        if (is_box) {
            box_depth = facts.depth;
            note_children(setup, query, node, &out.box_results[4u * box_index++], facts, out);
        }
    }
    for (uint32_t k = 0; k < out.counters.proxy_passes; ++k)
        out.pass_depths.push_back(out.children[out.passed[k]].depth);
    for (uint32_t k = 0; k < out.counters.proxies; ++k) {
        const uint32_t node = out.accepted[k];
        const ChildFacts& child = out.children[node];
        out.proxies.push_back(
            {node, child.depth, child.diagonal, child.distance, child.ratio, child.parent_ratio});
    }
}

}  // namespace bvhsim::visits
