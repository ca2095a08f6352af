// bvh_statistics.cpp: see bvh_statistics.h.
#include "bvhsim/bvh/bvh_statistics.h"

#include <vector>

#include "bvh_layout.h"
#include "bvhsim/bvh/aabb.h"

namespace bvhsim::bvh {

namespace {

Aabb child_box(std::span<const std::uint32_t> words, std::uint64_t node_word, int child) {
    const std::uint64_t w = node_word + BVH_BOX32_BOUNDS_WORD + 6 * child;
    Aabb box;
    box.lo = glm::vec3(bvh_as_f32(words[w]), bvh_as_f32(words[w + 1]), bvh_as_f32(words[w + 2]));
    box.hi =
        glm::vec3(bvh_as_f32(words[w + 3]), bvh_as_f32(words[w + 4]), bvh_as_f32(words[w + 5]));
    return box;
}

Aabb union_of_children(std::span<const std::uint32_t> words, std::uint64_t node_word) {
    Aabb box;
    for (int i = 0; i < 4; ++i)
        if (words[node_word + i] != BVH_INVALID_NODE) box.extend(child_box(words, node_word, i));
    return box;
}

}  // namespace

BvhStatistics measure_bvh(std::span<const std::uint32_t> words, const SahConstants& sah) {
    BvhStatistics stats;
    stats.bytes = words.size() * 4ull;
    if (words.size() < BVH_BOX32_WORDS) return stats;
    const double root_area = union_of_children(words, 0).half_area();
    const double inverse_root = root_area > 0.0 ? 1.0 / root_area : 0.0;
    double depth_sum = 0.0, box_area_sum = 0.0, leaf_area_sum = 0.0;
    struct Entry {
        std::uint64_t word;
        std::uint32_t depth;
    };
    std::vector<Entry> stack = {{0, 0}};
    while (!stack.empty()) {
        const Entry entry = stack.back();
        stack.pop_back();
        ++stats.box32_nodes;
        box_area_sum += root_area > 0.0 ? union_of_children(words, entry.word).half_area() : 1.0;
        for (int i = 0; i < 4; ++i) {
            const std::uint32_t pointer = words[entry.word + i];
            if (pointer == BVH_INVALID_NODE) continue;
            const std::uint32_t depth = entry.depth + 1;
            if (bvh_node_type(pointer) == BVH_NODE_BOX32) {
                stack.push_back({bvh_node_byte_offset(pointer) / 4, depth});
                continue;
            }
            ++stats.triangle_nodes;
            if (depth > stats.max_depth) stats.max_depth = depth;
            depth_sum += depth;
            leaf_area_sum += root_area > 0.0 ? child_box(words, entry.word, i).half_area() : 1.0;
        }
    }
    const double scale = root_area > 0.0 ? inverse_root : 1.0;
    stats.sah_cost = (box_area_sum * sah.traversal + leaf_area_sum * sah.triangle) * scale;
    if (stats.triangle_nodes > 0) {
        stats.mean_leaf_depth = depth_sum / static_cast<double>(stats.triangle_nodes);
        stats.bytes_per_triangle =
            static_cast<double>(stats.bytes) / static_cast<double>(stats.triangle_nodes);
    }
    return stats;
}

}  // namespace bvhsim::bvh
