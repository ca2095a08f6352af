// node_writers.h: the encoder's decisions per box node (box32 or box16, what each child is)
// and the writers of each node type (bvh_layout.h).
// docs/bvh_formats.md gives the rules and their sources.
#pragma once

#include <cstdint>
#include <span>

#include "bvhsim/bvh/aabb.h"
#include "bvhsim/bvh/binned_sah_builder.h"
#include "bvhsim/bvh/node_format.h"
#include "bvhsim/scene/scene.h"
#include "triangle_pair_fit.h"

namespace bvhsim::bvh {

class PairNodes;

/// What a box node's child is: a box node, a triangle node with one triangle, or a paired
/// triangle node (pair_nodes.h), which takes one child slot for its two triangles.
enum class ChildKind : std::uint8_t { kBox, kTriangle, kPair };

/// One box node as it is written: its children (BVH order), their boxes, box16 or box32, and
/// what each child is.
struct BoxPlan {
    BinaryNodeRef node[4];
    Aabb bounds[4];
    ChildKind kind[4] = {};
    PairFit pair[4];          ///< a pair child's stored rotations (triangle_pair_fit.h)
    bool left_first[4] = {};  ///< a pair child: its lower BVH-order triangle is type 0
    int count = 0;
    bool box16 = false;
    int triangle_nodes = 0;  ///< triangle nodes its triangle and pair children take

    bool is_box(int i) const { return kind[i] == ChildKind::kBox; }
    std::uint64_t own_bytes() const { return box16 ? 64 : 128; }
    std::uint64_t triangle_bytes() const { return 64ull * triangle_nodes; }
};

/// What the plans read: the scene's vertices in BVH order, the format and the emitters.
struct PlanInputs {
    const BinaryBvh* bvh = nullptr;
    const scene::Scene* scene = nullptr;
    std::span<const std::uint32_t> triangle_order;   ///< BVH order -> scene triangle
    std::span<const std::uint32_t> emissive_prefix;  ///< emitters before BVH index i
    NodeFormat format;
};

/// Fills `plan` (its children already set by the collapse) for a box node over `box_node`;
/// the root (`is_root`) is always box32, so the root pointer stays BVH_NODE_BOX32 at byte 0.
/// With `sizes_only`, the children's bounds are filled only where the box16 rule reads them
/// (Mixed): own_bytes() and triangle_bytes() are the full plan's, the bounds may be unset.
void plan_box(const PlanInputs& in, const PairNodes& pairs, const BinaryNodeRef& box_node,
              bool is_root, BoxPlan& plan, bool sizes_only = false);

/// The bytes a box node over binary `node` takes (128 box32, 64 box16) as plan_box would
/// choose it for the format's box16 mode, from `node`'s own box: exact for None, Mixed and
/// All, an estimate (box32 above four triangles) for Leaf, whose choice depends on the children.
std::uint32_t estimated_box_bytes(const PlanInputs& in, const BinaryNodeRef& node, bool is_root);

/// Writes a box32 node (with the LOD fields of docs/instruction.md §14) or a box16 node.
void write_box32(std::uint32_t* words, const BoxPlan& plan, const std::uint32_t pointers[4],
                 const BinaryNodeRef& box_node, std::uint32_t emissive_mask);
void write_box16(std::uint32_t* words, const BoxPlan& plan, const std::uint32_t pointers[4]);

/// Writes a triangle node holding BVH-order triangle `first` (type 0) and, when `second` is
/// not kNoTriangle, `second` as type 1 (V1, V3, V2), stored with the rotations of `fit`
/// (can_pair(first, second)).
inline constexpr std::uint32_t kNoTriangle = 0xffffffffu;
void write_triangle_node(std::uint32_t* words, const PlanInputs& in, std::uint32_t first,
                         std::uint32_t second = kNoTriangle, const PairFit& fit = {});

/// Whether BVH-order triangles `a` (as type 0) and `b` (as type 1) fit one node, and with which
/// rotations (fit_pair; rotations only when the format's pairs are rotated).
PairFit can_pair(const PlanInputs& in, std::uint32_t a, std::uint32_t b);

}  // namespace bvhsim::bvh
