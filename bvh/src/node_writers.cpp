// node_writers.cpp: see node_writers.h.
#include "node_writers.h"

#include <cmath>
#include <cstring>

#include "bvh_layout.h"
#include "bvhsim/bvh/box16_encoding.h"
#include "pair_nodes.h"

namespace bvhsim::bvh {

namespace {

constexpr std::uint32_t kQuietNaN = 0x7fc00000u;
constexpr std::uint32_t kHalfNaN = 0x7e00u;

glm::vec3 vertex_of(const PlanInputs& in, std::uint32_t bvh_index, int corner) {
    return in.scene->vertex(in.triangle_order[bvh_index], corner);
}

bool subtree_has_emitter(const PlanInputs& in, const BinaryNodeRef& node) {
    return in.emissive_prefix[node.first + node.count] != in.emissive_prefix[node.first];
}

// Mixed (gpurt BuildQBVH.hlsl, fp16BoxModeMixedSaThreshhold): the node's box as its fp16
// children bound it (the union of their decoded boxes) has at most `threshold` x the surface
// area of the node's fp32 box (the union of their fp32 boxes). A box rounded to infinity has
// no finite area and keeps the node box32.
bool fp16_area_within(const BoxPlan& plan, float threshold) {
    Aabb fp32_box, fp16_box;
    for (int i = 0; i < plan.count; ++i) {
        fp32_box.extend(plan.bounds[i]);
        fp16_box.extend(widen_half_box(round_box_outward(plan.bounds[i])));
    }
    const double fp32_area = fp32_box.half_area(), fp16_area = fp16_box.half_area();
    if (!std::isfinite(fp16_area)) return false;
    return fp16_area <= static_cast<double>(threshold) * fp32_area;
}

bool all_children_are_triangles(const BoxPlan& plan) {
    for (int i = 0; i < plan.count; ++i)
        if (plan.is_box(i)) return false;
    return true;
}

// A box16 node has no emissive mask (nor any other LOD field), so a node whose subtree holds
// an emitter stays box32: the extension then never accepts a box16 node's child that holds
// an emitter (docs/instruction.md §14).
bool chooses_box16(const PlanInputs& in, const BinaryNodeRef& box_node, bool is_root,
                   const BoxPlan& plan) {
    if (is_root || in.format.box16 == Box16Mode::kNone) return false;
    if (subtree_has_emitter(in, box_node)) return false;
    switch (in.format.box16) {
        case Box16Mode::kLeaf:
            return all_children_are_triangles(plan);
        case Box16Mode::kMixed:
            return fp16_area_within(plan, in.format.box16_threshold);
        case Box16Mode::kAll:
            return true;
        case Box16Mode::kNone:
            break;
    }
    return false;
}

void store_bounds32(BvhBox32Node& box, int i, const Aabb& bounds) {
    for (int k = 0; k < 3; ++k) {
        box.bounds[i][k] = bounds.lo[k];
        box.bounds[i][3 + k] = bounds.hi[k];
    }
}

}  // namespace

PairFit can_pair(const PlanInputs& in, std::uint32_t a, std::uint32_t b) {
    const glm::vec3 first[3] = {vertex_of(in, a, 0), vertex_of(in, a, 1), vertex_of(in, a, 2)};
    const glm::vec3 second[3] = {vertex_of(in, b, 0), vertex_of(in, b, 1), vertex_of(in, b, 2)};
    return fit_pair(first, second, in.format.rotated_pairs);
}

std::uint32_t estimated_box_bytes(const PlanInputs& in, const BinaryNodeRef& node, bool is_root) {
    BoxPlan plan;
    plan.count = 1;
    plan.node[0] = node;
    plan.bounds[0] = node.is_leaf() ? triangle_box(*in.scene, in.triangle_order[node.first])
                                    : in.bvh->bounds(node);
    if (in.format.box16 == Box16Mode::kLeaf) return node.count <= 4 && !is_root ? 64u : 128u;
    return chooses_box16(in, node, is_root, plan) ? 64u : 128u;
}

void plan_box(const PlanInputs& in, const PairNodes& pairs, const BinaryNodeRef& box_node,
              bool is_root, BoxPlan& plan, bool sizes_only) {
    plan.triangle_nodes = 0;
    if (sizes_only && in.format.box16 != Box16Mode::kMixed) {  // no bounds read
        for (int i = 0; i < plan.count; ++i) {
            const BinaryNodeRef& child = plan.node[i];
            plan.kind[i] = child.is_leaf()        ? ChildKind::kTriangle
                           : pairs.is_pair(child) ? ChildKind::kPair
                                                  : ChildKind::kBox;
            if (!plan.is_box(i)) ++plan.triangle_nodes;
        }
        plan.box16 = chooses_box16(in, box_node, is_root, plan);
        return;
    }
    for (int i = 0; i < plan.count; ++i) {
        const BinaryNodeRef& child = plan.node[i];
        // A triangle's box is the one the builder split it off with; a pair's, its two
        // triangles' (gpurt BuildQBVH.hlsl GetScratchNodeBoundingBoxTS: the pair's union).
        if (child.is_leaf()) {
            plan.kind[i] = ChildKind::kTriangle;
            plan.bounds[i] = triangle_box(*in.scene, in.triangle_order[child.first]);
        } else if (pairs.is_pair(child)) {
            plan.kind[i] = ChildKind::kPair;
            plan.bounds[i] = triangle_box(*in.scene, in.triangle_order[child.first]);
            plan.bounds[i].extend(triangle_box(*in.scene, in.triangle_order[child.first + 1]));
            plan.pair[i] = pairs.fit(child, &plan.left_first[i]);
        } else {
            plan.kind[i] = ChildKind::kBox;
            plan.bounds[i] = in.bvh->bounds(child);
        }
        if (!plan.is_box(i)) ++plan.triangle_nodes;
    }
    plan.box16 = chooses_box16(in, box_node, is_root, plan);
}

void write_box32(std::uint32_t* words, const BoxPlan& plan, const std::uint32_t pointers[4],
                 const BinaryNodeRef& box_node, std::uint32_t emissive_mask) {
    BvhBox32Node box;
    for (int i = 0; i < 4; ++i) {
        if (i < plan.count) {
            box.child[i] = pointers[i];
            store_bounds32(box, i, plan.bounds[i]);
            continue;
        }
        box.child[i] = BVH_INVALID_NODE;
        for (int k = 0; k < 6; ++k) std::memcpy(&box.bounds[i][k], &kQuietNaN, 4);
    }
    box.first_triangle = box_node.first;
    box.triangle_count = box_node.count;
    box.emissive_mask = emissive_mask;
    box.reserved = 0;
    std::memcpy(words, &box, sizeof box);
}

// Layout: bvh_layout.h BvhBox16Node (gpurt BoxNode1_0.hlsli). Empty slots: NaN halves, which
// the box test misses as it misses a box32's NaN box.
void write_box16(std::uint32_t* words, const BoxPlan& plan, const std::uint32_t pointers[4]) {
    BvhBox16Node box;
    for (int i = 0; i < 4; ++i) {
        std::uint32_t half[6];
        if (i < plan.count) {
            const HalfBox rounded = round_box_outward(plan.bounds[i]);
            for (int k = 0; k < 6; ++k) half[k] = rounded.half[k];
        } else {
            for (int k = 0; k < 6; ++k) half[k] = kHalfNaN;
        }
        box.child[i] = i < plan.count ? pointers[i] : BVH_INVALID_NODE;
        for (int d = 0; d < 3; ++d) box.bounds[i][d] = half[2 * d] | (half[2 * d + 1] << 16);
    }
    std::memcpy(words, &box, sizeof box);
}

void write_triangle_node(std::uint32_t* words, const PlanInputs& in, std::uint32_t first,
                         std::uint32_t second, const PairFit& fit) {
    BvhTriangleNode node;
    std::memset(&node, 0, sizeof node);
    // V0..V2: the first triangle from its rotation's vertex on (unpaired: rotation 0).
    const int r0 = second != kNoTriangle ? fit.first_rotation : 0;
    for (int corner = 0; corner < 3; ++corner) {
        const glm::vec3 p = vertex_of(in, first, (corner + r0) % 3);
        for (int a = 0; a < 3; ++a) node.v[corner][a] = p[a];
    }
    node.triangle_id = rotation_id_byte(r0);
    if (second != kNoTriangle) {
        // Type 1 reads (V1, V3, V2) = the second triangle from its rotation's vertex on: V3 is
        // its vertex r1 + 1 (its middle vertex when unrotated, the identity swizzle).
        const glm::vec3 p = vertex_of(in, second, (fit.second_rotation + 1) % 3);
        for (int a = 0; a < 3; ++a) node.v[3][a] = p[a];
        node.triangle_id |= rotation_id_byte(fit.second_rotation) << 8;
    }
    std::memcpy(words, &node, sizeof node);
    // The primitive index of triangle type t at word 12 + t (the V4 slot types 0 and 1
    // never read); RADV's word 12 for an unpaired triangle.
    words[BVH_TRIANGLE_PRIMITIVE_WORD] = first;
    if (second != kNoTriangle) words[BVH_TRIANGLE_PRIMITIVE_WORD + 1] = second;
}

}  // namespace bvhsim::bvh
