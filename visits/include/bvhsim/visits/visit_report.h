// visit_report.h: the node-visit statistics report of an exact and a LOD run side by side:
// totals, rays and outcomes, fetches by BVH depth, accepted proxies and the hot nodes, by ray
// type and by bounce. The keys are the `bvhsim visits` JSON contract (docs/visits.md).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "bvhsim/visits/run_visits.h"

namespace bvhsim::visits {

struct ReportOptions {
    size_t hot_nodes = 20;  ///< how many of the most fetched nodes to list
};

/// `exact` and/or `lod` (at least one). With both, the rays are paired by batch and index
/// (and must be the same query) to classify outcomes, and `lod` gains the *_saved fields.
nlohmann::ordered_json visits_report(const RunVisits* exact, const RunVisits* lod,
                                     const BvhNodeMemory& memory, const ReportOptions& options);

/// (old, new): the report's keys that call counts of instructions fetches, and the correctly
/// named key written beside each wherever it appears (the old one kept, deprecated).
const std::vector<std::pair<std::string, std::string>>& visits_renamed_keys();

/// Triangles under a node: 1 for a triangle node, the box32 node's stored subtree count
/// (bytes 116..119), or the sum over a box16 node's children.
uint64_t triangles_under(const BvhNodeMemory& memory, uint32_t node);

}  // namespace bvhsim::visits
