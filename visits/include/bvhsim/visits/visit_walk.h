// visit_walk.h: re-walks one ray's traversal against the node memory image and records, for
// every node it fetches, what the recorded instruction stream alone does not say: the node's
// depth, whether its box holds the ray's origin, and for every child the extension accepts,
// the box's size, distance and size-test ratio. The loop is Listing 1 of
// traversal/core/bvh_traverse.h step for step, with the same instruction model calls, so its
// stream, counters and hit must equal the recorded ones bit for bit; the callers check that.
#pragma once

#include <cstdint>
#include <vector>

#include "bvh_traverse.h"

namespace bvhsim::visits {

/// One issued instruction.
struct FetchEvent {
    uint32_t node = BVH_INVALID_NODE;
    uint16_t depth = 0;         ///< root = 0, a child one more than its parent
    uint8_t box = 0;            ///< 1 for a box node, 0 for a triangle node
    uint8_t origin_inside = 0;  ///< box node whose box holds the origin (t_enter <= 0)
    float diagonal = 0.0f;      ///< |max - min| of the node's box (its parent's child box)
};

/// One child the extension accepted (every one the proxies counter counts).
struct ProxyEvent {
    uint32_t node = BVH_INVALID_NODE;  ///< the accepted child's pointer
    uint16_t depth = 0;                ///< the child's depth
    float diagonal = 0.0f;             ///< |d|
    float distance = 0.0f;             ///< |c|, origin to box centre
    float ratio = 0.0f;                ///< |d| / (2 |c| tan + 2 w): below 1 when accepted
    float parent_ratio = 0.0f;  ///< the fetched (rejected) parent's own ratio; NaN at the root
};

struct RayWalk {
    std::vector<FetchEvent> fetches;
    std::vector<ProxyEvent> proxies;
    /// Size-test ratios of every child the LOD test examined (hit, not emissive, origin
    /// outside), accepted or not: how close the boxes came to the threshold.
    std::vector<float> candidate_ratios;
    BvhTraversalHit hit{};
    BvhRayCounters counters{};
};

/// What a walk needs besides the ray: the image, the T#, the model options and stack limit
/// the rays were traced with, and the root.
struct WalkSetup {
    BvhNodeMemory memory{};
    BvhDescriptor desc{};
    uint32_t root = BVH_NODE_BOX32;
    uint32_t model_options = 0;
    uint32_t stack_limit = BVH_TRAVERSAL_STACK_CAPACITY;
    float root_diagonal = 0.0f;  ///< the root's box: the union of its children's boxes
};

/// The diagonal of the union of a box node's valid child boxes (0 for a non-box root).
float root_box_diagonal(const BvhNodeMemory& memory, const BvhDescriptor& desc, uint32_t root);

/// Re-walks `ray`; `out` is cleared first.
void walk_ray(const WalkSetup& setup, const BvhTraversalRay& ray, RayWalk& out);

}  // namespace bvhsim::visits
