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
};

/// A binary node. Triangles [first, first + count) of the BVH order are its subtree; an inner
/// node's children are nodes[left_child] and nodes[left_child + 1] (allocated as a pair); a
/// leaf (count == 1) has left_child == 0 (the root is node 0, never a child).
struct BinaryNode {
    Aabb bounds;
    std::uint32_t first = 0;
    std::uint32_t count = 0;
    std::uint32_t left_child = 0;
    bool is_leaf() const { return count == 1; }
};

struct BinaryBvh {
    std::vector<BinaryNode> nodes;              ///< nodes[0] is the root; 2n - 1 nodes
    std::vector<std::uint32_t> triangle_order;  ///< BVH order index -> original triangle index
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
