// bvh_validator.h: walks a node memory image from the root and checks every invariant of
// bvh_image.h / docs/instruction.md §14:
//   - the root is a box32 node at byte 0; every pointer lies inside the image (64 B slots);
//   - node types are box32 (5), box16 (4) or triangle types 0 and 1; no node is reached twice
//     (no cycles or sharing, overlapping nodes included), except a paired triangle node, which
//     its box reaches as type 0 and type 1 (a type 1 pointer needs its type 0 sibling);
//   - each valid child box (box16: as decoded) contains its subtree's triangles in fp32 (min <=
//     every vertex coordinate <= max); empty slots are BVH_INVALID_NODE with NaN boxes;
//   - subtree ranges are exact: the root covers [0, n), the valid children's ranges partition
//     the parent's range in child order, a triangle node's range is its own primitive index;
//   - emissive masks are exact (bit i = child i's subtree holds an emissive triangle, no bits
//     for empty slots or above bit 3); a box16 node's subtree holds no emitter;
//   - a box16 node's range record holds its subtree's range; other records are 0;
//   - every triangle 0..n-1 is reached exactly once; triangle ID dwords are the identity 9
//     (0x909 for a pair);
//   - optionally, each triangle's vertices (type 1: V1, V3, V2) are the scene triangle
//     triangle_order[i], so a pair shares its edge V1-V2 with both triangles in scene order.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "bvhsim/bvh/bvh_image.h"
#include "bvhsim/scene/scene.h"

namespace bvhsim::bvh {

struct Violation {
    std::uint64_t byte_offset = 0;  ///< the node where it was found
    std::string message;
};

struct ValidationReport {
    std::vector<Violation> violations;  ///< the first max_reported ones
    std::size_t total = 0;              ///< how many were found in all
    bool ok() const { return total == 0; }
    /// "<total> violation(s); first: @0x80: <message>", or "ok".
    std::string summary() const;
};

struct ValidationOptions {
    std::size_t max_reported = 64;
    /// When set (with triangle_order), triangle nodes are compared with the scene's vertices.
    const scene::Scene* scene = nullptr;
    std::span<const std::uint32_t> triangle_order;
    /// BvhImage::range_table_offset: where the nodes end and the range records start (0: none).
    std::uint64_t range_table_offset = 0;
};

/// Checks `words` against the per-triangle emissive flags (BVH order; their count is the
/// triangle count).
ValidationReport validate_node_image(std::span<const std::uint32_t> words,
                                     std::span<const std::uint8_t> emissive_bvh_order,
                                     const ValidationOptions& options = {});

/// validate_node_image on an image, with its scene; throws std::runtime_error with the
/// summary when anything is wrong.
void check_node_image(const BvhImage& image, const scene::Scene* scene = nullptr);

/// The coverage table (coverage_table.h) recomputed from the nodes and compared word for word;
/// throws std::runtime_error naming the first word that differs. An image without one passes.
void check_coverage_table(const BvhImage& image);

}  // namespace bvhsim::bvh
