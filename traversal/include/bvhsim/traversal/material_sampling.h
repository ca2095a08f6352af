// Stochastic material sampling at a proxy hit (paper §2.2; docs/traversal.md §2-3): read the
// proxy's triangle range (its box32 node's bytes 112..119, a box16 node's range record:
// one extra fetch, which the caller counts; a triangle-node child is its own range), pick one
// triangle of it with a
// per-ray random number, and sample a random barycentric on it to interpolate its UVs.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace bvhsim::traversal {

struct TriangleRange {
    uint32_t first = 0;  ///< BVH order
    uint32_t count = 0;
};

/// The range of the subtree a proxy child pointer names, read from the node image; a box16
/// child's from its range record in the table at byte `range_table_offset`
/// (bvh::BvhImage::range_table_offset; isa_model/core/bvh_layout.h bvh_range_record_word).
TriangleRange proxy_range(std::span<const uint32_t> image, uint32_t child_pointer,
                          uint64_t range_table_offset = 0);

/// Uniform over the range (the paper's method): first + floor(u * count), u in [0, 1).
uint32_t sample_uniform(const TriangleRange& range, float u);

/// Area-weighted sampling (the paper's future work): a prefix sum of triangle areas in BVH
/// order, so any subtree's range is sampled by one binary search. Memory: 8 bytes per
/// triangle (double sums keep ranges of 10 M triangles exact to ~1e-16 relative).
class AreaWeightedSampler {
  public:
    explicit AreaWeightedSampler(std::span<const float> areas_bvh_order);
    uint32_t sample(const TriangleRange& range, float u) const;
    size_t memory_bytes() const { return m_prefix.size() * sizeof(double); }

  private:
    std::vector<double> m_prefix;  // m_prefix[i] = sum of areas [0, i)
};

/// A uniform point on a triangle from two uniforms (Turk 1990 / Osada et al. 2002): the
/// barycentrics (u, v) of vertices b and c.
glm::vec2 sample_barycentric(float u1, float u2);

}  // namespace bvhsim::traversal
