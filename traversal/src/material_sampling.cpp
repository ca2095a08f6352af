#include "bvhsim/traversal/material_sampling.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bvh_layout.h"

namespace bvhsim::traversal {

TriangleRange proxy_range(std::span<const uint32_t> image, uint32_t child_pointer,
                          uint64_t range_table_offset) {
    const uint64_t word = bvh_node_byte_offset(child_pointer) / 4;
    const uint32_t type = bvh_node_type(child_pointer);
    if (type == BVH_NODE_BOX32 && word + BVH_BOX32_WORDS <= image.size())
        return {image[word + BVH_BOX32_FIRST_TRIANGLE_WORD],
                image[word + BVH_BOX32_TRIANGLE_COUNT_WORD]};
    if (bvh_is_triangle_type(type) && word + BVH_TRIANGLE_WORDS <= image.size())
        return {image[bvh_triangle_primitive_word(child_pointer)], 1};
    if (type == BVH_NODE_BOX16 && range_table_offset != 0) {
        const uint64_t record = bvh_range_record_word(range_table_offset / 4, child_pointer);
        if (record + BVH_RANGE_RECORD_WORDS <= image.size())
            return {image[record], image[record + 1]};
    }
    throw std::out_of_range("proxy pointer outside the node image");
}

uint32_t sample_uniform(const TriangleRange& range, float u) {
    if (range.count == 0) throw std::invalid_argument("empty triangle range");
    const auto offset = static_cast<uint32_t>(static_cast<double>(u) * range.count);
    return range.first + std::min(offset, range.count - 1);
}

AreaWeightedSampler::AreaWeightedSampler(std::span<const float> areas)
    : m_prefix(areas.size() + 1, 0.0) {
    for (size_t i = 0; i < areas.size(); ++i)
        m_prefix[i + 1] = m_prefix[i] + std::max(0.0f, areas[i]);
}

uint32_t AreaWeightedSampler::sample(const TriangleRange& range, float u) const {
    if (range.count == 0 || static_cast<size_t>(range.first) + range.count >= m_prefix.size())
        throw std::invalid_argument("triangle range outside the sampler");
    const double low = m_prefix[range.first], high = m_prefix[range.first + range.count];
    if (!(high > low)) return sample_uniform(range, u);  // all degenerate: fall back to uniform
    const double target = low + static_cast<double>(u) * (high - low);
    // The first triangle whose running sum passes the target.
    const auto begin = m_prefix.begin() + range.first + 1,
               end = m_prefix.begin() + range.first + range.count + 1;
    const auto it = std::upper_bound(begin, end, target);
    const auto index = static_cast<uint32_t>(std::min<ptrdiff_t>(it - begin, range.count - 1));
    return range.first + index;
}

glm::vec2 sample_barycentric(float u1, float u2) {
    const float r = std::sqrt(u1);
    return {r * (1.0f - u2), r * u2};
}

}  // namespace bvhsim::traversal
