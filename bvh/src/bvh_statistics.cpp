// bvh_statistics.cpp: see bvh_statistics.h.
#include "bvhsim/bvh/bvh_statistics.h"

#include <vector>

#include "bvh_intersect.h"
#include "bvhsim/bvh/aabb.h"

namespace bvhsim::bvh {

namespace {

// A box node's four child boxes as the instruction reads them (box16 decoded exactly).
struct ChildBoxes {
    Aabb box[4];
    std::uint32_t child[4];
};

ChildBoxes read_children(std::span<const std::uint32_t> words, std::uint32_t pointer) {
    const BvhNodeMemory memory{words.data(), words.size(), nullptr, 0};
    const std::uint64_t node_word = bvh_node_byte_offset(pointer) / 4;
    BvhBoxBounds bounds;
    bvh_load_child_boxes(&memory, node_word, bvh_node_type(pointer), &bounds);
    ChildBoxes out;
    for (int i = 0; i < 4; ++i) {
        out.child[i] = words[node_word + BVH_BOX32_CHILD_WORD + i];
        for (int a = 0; a < 3; ++a) {
            out.box[i].lo[a] = bounds.min[a][i];
            out.box[i].hi[a] = bounds.max[a][i];
        }
    }
    return out;
}

Aabb union_of_children(const ChildBoxes& node) {
    Aabb box;
    for (int i = 0; i < 4; ++i)
        if (node.child[i] != BVH_INVALID_NODE) box.extend(node.box[i]);
    return box;
}

}  // namespace

BvhStatistics measure_bvh(std::span<const std::uint32_t> words, const SahConstants& sah,
                          std::uint64_t range_table_offset) {
    BvhStatistics stats;
    stats.bytes = words.size() * 4ull;
    stats.node_bytes = range_table_offset ? range_table_offset : stats.bytes;
    stats.range_bytes = stats.bytes - stats.node_bytes;
    if (words.size() < BVH_BOX32_WORDS) return stats;
    const double root_area = union_of_children(read_children(words, BVH_NODE_BOX32)).half_area();
    const double inverse_root = root_area > 0.0 ? 1.0 / root_area : 0.0;
    double depth_sum = 0.0, box_area_sum = 0.0, leaf_area_sum = 0.0;
    struct Entry {
        std::uint32_t pointer;
        std::uint32_t depth;
    };
    std::vector<Entry> stack = {{BVH_NODE_BOX32, 0}};
    while (!stack.empty()) {
        const Entry entry = stack.back();
        stack.pop_back();
        ++(bvh_node_type(entry.pointer) == BVH_NODE_BOX16 ? stats.box16_nodes : stats.box32_nodes);
        const ChildBoxes node = read_children(words, entry.pointer);
        box_area_sum += root_area > 0.0 ? union_of_children(node).half_area() : 1.0;
        for (int i = 0; i < 4; ++i) {
            const std::uint32_t pointer = node.child[i];
            if (pointer == BVH_INVALID_NODE) continue;
            const std::uint32_t depth = entry.depth + 1;
            if (bvh_is_box_type(bvh_node_type(pointer))) {
                stack.push_back({pointer, depth});
                continue;
            }
            // A pair's one pointer (type 1) stands for both its triangles, each a test.
            const std::uint32_t triangles = bvh_is_pair_pointer(pointer) ? 2u : 1u;
            stats.triangles += triangles;
            ++stats.triangle_nodes;
            stats.paired_nodes += triangles - 1u;
            if (depth > stats.max_depth) stats.max_depth = depth;
            depth_sum += depth * triangles;
            leaf_area_sum += (root_area > 0.0 ? node.box[i].half_area() : 1.0) * triangles;
        }
    }
    const double scale = root_area > 0.0 ? inverse_root : 1.0;
    stats.sah_cost = (box_area_sum * sah.traversal + leaf_area_sum * sah.triangle) * scale;
    if (stats.triangles > 0) {
        const double triangles = static_cast<double>(stats.triangles);
        stats.mean_leaf_depth = depth_sum / triangles;
        stats.bytes_per_triangle = static_cast<double>(stats.node_bytes) / triangles;
        stats.range_bytes_per_triangle = static_cast<double>(stats.range_bytes) / triangles;
    }
    return stats;
}

}  // namespace bvhsim::bvh
