// binned_sah_builder.h: a binary BVH by binned SAH (Wald, "On fast construction of SAH-based
// bounding volume hierarchies", IRT 2007), one triangle per leaf, built in parallel over
// subtrees and deterministic: the tree (and so the node memory image) is the same for any
// thread count, because each subtree's split depends only on the triangles of its own range.
//
// The 4-wide node memory image is made from it by node_image_encoder.h (collapse, Embree and
// tinybvh style: one canonical binary BVH converted to the hardware layout).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "bvhsim/bvh/aabb.h"
#include "bvhsim/bvh/node_format.h"
#include "bvhsim/scene/scene.h"

namespace bvhsim::bvh {

struct BuildConfig {
    /// SAH bins per axis; 16 is the usual speed/quality balance for binned builders (Wald
    /// 2007 uses 16 to 32).
    int bins = 16;
    /// Worker threads; 0 = every hardware thread. The result does not depend on it.
    int threads = 0;
    /// A subtree with fewer triangles than this is built by one thread without handing
    /// work to others (task granularity).
    std::size_t parallel_threshold = 8192;
    /// The node formats the encoder writes (node_format.h): RADV's by default.
    NodeFormat format;
    /// Also compute the coverage table beside the nodes (BvhImage::coverage), which only the
    /// coverage LOD policy reads (docs/lod_policies.md §6); off, the image has none and every
    /// coverage reads as full. It takes longer than the build on large scenes.
    bool coverage_table = false;
};

/// An inner node of the binary BVH (a subtree of at least two triangles): its box and the
/// triangle count of its left child. Only inner nodes are stored, numbered in preorder: node p's
/// left child, when inner, is p + 1 (its subtree's left_count - 1 inner nodes are
/// p + 1 .. p + left_count - 1) and its right child, when inner, is p + left_count. So the
/// numbering follows from the triangle counts alone (the same for any thread count), n triangles
/// take n - 1 nodes, and a leaf (one triangle) needs none: its box is its triangle's
/// (triangle_box), the box the builder split it off with.
struct BinaryNode {
    Aabb bounds;
    std::uint32_t left_count = 0;
};

/// A node reached from the root: its triangles [first, first + count) in BVH order, and for an
/// inner node (count >= 2) its slot in BinaryBvh::nodes (a leaf's `index` names no node).
struct BinaryNodeRef {
    std::uint32_t index = 0;
    std::uint32_t first = 0;
    std::uint32_t count = 0;
    bool is_leaf() const { return count == 1; }
};

struct BinaryBvh {
    std::vector<BinaryNode> nodes;              ///< inner nodes in preorder; n - 1 of them
    std::vector<std::uint32_t> triangle_order;  ///< BVH order index -> original triangle index

    /// The root: all n triangles (n - 1 inner nodes, so this holds without triangle_order).
    BinaryNodeRef root() const { return {0, 0, static_cast<std::uint32_t>(nodes.size() + 1)}; }
    /// The children of an inner node.
    BinaryNodeRef left(const BinaryNodeRef& node) const {
        return {node.index + 1, node.first, nodes[node.index].left_count};
    }
    BinaryNodeRef right(const BinaryNodeRef& node) const {
        const std::uint32_t left_count = nodes[node.index].left_count;
        return {node.index + left_count, node.first + left_count, node.count - left_count};
    }
    /// An inner node's box (a leaf's is its triangle's box).
    const Aabb& bounds(const BinaryNodeRef& node) const { return nodes[node.index].bounds; }
};

/// Builds over triangle boxes (one per triangle, original order). Throws std::invalid_argument
/// for no triangles or more than 2^31.
BinaryBvh build_binned_sah(std::span<const Aabb> triangle_bounds, const BuildConfig& config = {});

/// The same tree as build_binned_sah over triangle_box(scene, t) for every triangle, reading the
/// boxes straight from the scene (no array of them; validated scenes only, see
/// scene::check_scene).
BinaryBvh build_scene_binned_sah(const scene::Scene& scene, const BuildConfig& config = {});

/// Triangle t's box: the exact fp32 min/max of its vertices.
inline Aabb triangle_box(const scene::Scene& scene, std::size_t t) {
    Aabb box;
    for (int corner = 0; corner < 3; ++corner) box.extend(scene.vertex(t, corner));
    return box;
}

}  // namespace bvhsim::bvh
