// ray_observation.h: one ray's traversal as the visits report sees it. The ray is traced by
// Listing 1 itself (bvh_traverse_observed in traversal/core/bvh_traverse.h) with its events on;
// from the stream, the box results and the accepted children, and the node image, follow what a
// recorded stream alone does not say: every fetched node's depth, whether its box holds the
// ray's origin, and for every accepted child its box's size, distance and size-test ratio.
// A trace or the OpenCL backend records no events, so the collector traces the rays again here
// and requires stream, counters and hit to equal the record bit for bit (run_visits.h).
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "bvh_traverse.h"

namespace bvhsim::visits {

/// One stream entry: an issued instruction, or the coverage proxy's read of the coverage
/// table that follows a box node (docs/lod_policies.md §6: type BVH_MEMORY_READ_TYPE).
struct FetchEvent {
    uint32_t node = BVH_INVALID_NODE;
    uint16_t depth = 0;         ///< root = 0, a child one more than its parent; a read: its box's
    uint8_t box = 0;            ///< 1 for a box node, 0 for a triangle node (or a read)
    uint8_t origin_inside = 0;  ///< box node whose box holds the origin (t_enter <= 0)
    float diagonal = 0.0f;      ///< |max - min| of the node's box (its parent's child box)
    uint8_t coverage_read = 0;  ///< 1: a coverage-table read, no instruction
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

/// What the parent's box test said about a child it hit.
struct ChildFacts {
    uint16_t depth = 0;
    uint8_t origin_inside = 0;
    float diagonal = 0.0f, distance = 0.0f, ratio = 0.0f, parent_ratio = 0.0f;
};

struct RayObservation {
    std::vector<FetchEvent> fetches;
    std::vector<ProxyEvent> proxies;
    /// Size-test ratios of every child the LOD test examined (hit, not emissive, origin
    /// outside), accepted or not: how close the boxes came to the threshold.
    std::vector<float> candidate_ratios;
    std::vector<uint16_t> candidate_depths;  ///< the depth of each candidate, in the same order
    /// The depth of each child the coverage proxy passed by (counters.proxy_passes of them).
    std::vector<uint16_t> pass_depths;
    BvhTraversalHit hit{};
    BvhRayCounters counters{};
    /// The loop's own record: its stream and events (reused from ray to ray).
    std::vector<uint32_t> stream, box_results, accepted, passed;
    std::unordered_map<uint32_t, ChildFacts> children;  ///< hit children by pointer
};

/// What a trace needs besides the ray: the image (with its coverage table where the rays' policy
/// reads one), the T#, the model options and stack limit the rays were traced with, and the
/// root.
struct TraceSetup {
    BvhNodeMemory memory{};
    BvhDescriptor desc{};
    uint32_t root = BVH_NODE_BOX32;
    uint32_t model_options = 0;
    uint32_t stack_limit = BVH_TRAVERSAL_STACK_CAPACITY;
    float root_diagonal = 0.0f;  ///< the root's box: the union of its children's boxes
};

/// The diagonal of the union of a box node's valid child boxes (0 for a non-box root).
float root_box_diagonal(const BvhNodeMemory& memory, const BvhDescriptor& desc, uint32_t root);

/// Traces `ray` with the loop's events on and derives its fetches, proxies and candidate
/// ratios; `out` is overwritten.
void observe_ray(const TraceSetup& setup, const BvhTraversalRay& ray, RayObservation& out);

}  // namespace bvhsim::visits
