// coverage_table.h: the coverage table of a node image (isa_model/core/bvh_layout.h,
// docs/bvh_formats.md "Coverage table"), which the coverage-aware LOD proxy reads
// (docs/lod_policies.md §6): per child of a box node and per axis, the fraction of the face of
// the child's box (the box projected along that axis) that its subtree's triangles cover.
//
// Estimator: a 16 x 16 raster per face, a cell covered when its centre lies in (or on the edge
// of) some triangle's projection, so overlapping triangles count once. A box's raster is the
// union of its triangle children's (rasterised in its grid) and its box children's rasters
// resampled into its grid (each parent cell takes the child cell its centre falls in). The
// estimate is exact for a face covered whole or not at all; otherwise its error is that of
// point sampling at 1/16 of the face's side per nesting level (a triangle's covered share is
// off by at most about its perimeter times half a cell; tests/bvh/coverage_table_test.cpp
// states the bounds it checks). A triangle edge-on to an axis covers nothing on it.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "bvh_box_reference.h"

namespace bvhsim::bvh {

inline constexpr int kCoverageCells = 16;  ///< raster cells per face side

/// Three vertices, fp32 as the node image stores them.
using CoverageTriangle = std::array<std::array<float, 3>, 3>;

/// The coverage bytes (x, y, z) of `triangles` in `box`: covered cells c of 256 -> (255 c + 128)
/// / 256, so 256 cells give 255 and none 0.
std::array<std::uint8_t, 3> face_coverage(std::span<const CoverageTriangle> triangles,
                                          const BvhAabb& box);

/// The coverage table of the node image `words` whose nodes are its first `node_bytes` bytes,
/// root box32 at byte 0: BVH_COVERAGE_WORDS_PER_SLOT words per 64 B node slot, each box node's
/// and triangle's entry computed on the box its parent stores for it (box16: the decoded,
/// outward-rounded box the instruction tests); other words 0. The same bits on any thread count.
std::vector<std::uint32_t> coverage_table(std::span<const std::uint32_t> words,
                                          std::uint64_t node_bytes, int threads);

}  // namespace bvhsim::bvh
