// paired_build.cpp: see paired_build.h.
#include "paired_build.h"

#include <algorithm>
#include <cstring>

namespace bvhsim::bvh {

namespace {

// The bits of two vertices, as one key (an edge, in a fixed direction).
struct EdgeKey {
    std::uint32_t bits[6];
    bool operator==(const EdgeKey& other) const {
        return std::memcmp(bits, other.bits, sizeof bits) == 0;
    }
    bool operator<(const EdgeKey& other) const {
        return std::memcmp(bits, other.bits, sizeof bits) < 0;
    }
};

EdgeKey edge_key(glm::vec3 from, glm::vec3 to) {
    EdgeKey key;
    std::memcpy(key.bits, &from, 12);
    std::memcpy(key.bits + 3, &to, 12);
    return key;
}

}  // namespace

std::vector<std::uint32_t> find_scene_pairs(const scene::Scene& scene) {
    const auto n = static_cast<std::uint32_t>(scene.triangle_count());
    // Each triangle as a second (type 1) triangle: the key of its (first, third) vertices.
    std::vector<std::pair<EdgeKey, std::uint32_t>> seconds(n);
    for (std::uint32_t t = 0; t < n; ++t)
        seconds[t] = {edge_key(scene.vertex(t, 0), scene.vertex(t, 2)), t};
    std::sort(seconds.begin(), seconds.end(), [](const auto& a, const auto& b) {
        return a.first < b.first || (a.first == b.first && a.second < b.second);
    });
    std::vector<std::uint32_t> partner(n, kUnpaired);
    for (std::uint32_t a = 0; a < n; ++a) {
        if (partner[a] != kUnpaired) continue;
        // a as the first (type 0) triangle: a second whose (first, third) are a's (second,
        // third); the lowest-numbered free one.
        const EdgeKey wanted = edge_key(scene.vertex(a, 1), scene.vertex(a, 2));
        auto it = std::lower_bound(seconds.begin(), seconds.end(), wanted,
                                   [](const std::pair<EdgeKey, std::uint32_t>& entry,
                                      const EdgeKey& key) { return entry.first < key; });
        for (; it != seconds.end() && it->first == wanted; ++it) {
            const std::uint32_t b = it->second;
            if (b == a || partner[b] != kUnpaired) continue;
            partner[a] = b;
            partner[b] = a;
            break;
        }
    }
    return partner;
}

BinaryBvh build_paired_binned_sah(const scene::Scene& scene, const BuildConfig& config) {
    const std::vector<std::uint32_t> partner = find_scene_pairs(scene);
    // Units: every unpaired triangle and every pair (named by its lower triangle), in order.
    std::vector<std::uint32_t> unit_first;
    std::vector<Aabb> unit_boxes;
    for (std::uint32_t t = 0; t < partner.size(); ++t) {
        if (partner[t] != kUnpaired && partner[t] < t) continue;
        Aabb box = triangle_box(scene, t);
        if (partner[t] != kUnpaired) box.extend(triangle_box(scene, partner[t]));
        unit_first.push_back(t);
        unit_boxes.push_back(box);
    }
    const BinaryBvh units = build_binned_sah(unit_boxes, config);
    // The same tree over triangles, in preorder: a pair unit becomes an inner node (its box,
    // left_count 1) over its two triangles.
    BinaryBvh out;
    out.nodes.reserve(partner.size());
    out.triangle_order.reserve(partner.size());
    std::vector<std::uint32_t> unit_triangles(units.triangle_order.size() + 1, 0);
    for (std::size_t k = 0; k < units.triangle_order.size(); ++k)
        unit_triangles[k + 1] =
            unit_triangles[k] + (partner[unit_first[units.triangle_order[k]]] != kUnpaired ? 2 : 1);
    auto triangles_of = [&](const BinaryNodeRef& ref) {
        return unit_triangles[ref.first + ref.count] - unit_triangles[ref.first];
    };
    std::vector<BinaryNodeRef> stack = {units.root()};
    while (!stack.empty()) {
        const BinaryNodeRef ref = stack.back();
        stack.pop_back();
        if (ref.is_leaf()) {
            const std::uint32_t t = unit_first[units.triangle_order[ref.first]];
            out.triangle_order.push_back(t);
            if (partner[t] == kUnpaired) continue;
            out.nodes.push_back({unit_boxes[units.triangle_order[ref.first]], 1});
            out.triangle_order.push_back(partner[t]);
            continue;
        }
        const BinaryNodeRef left = units.left(ref), right = units.right(ref);
        out.nodes.push_back({units.bounds(ref), triangles_of(left)});
        stack.push_back(right);
        stack.push_back(left);
    }
    return out;
}

}  // namespace bvhsim::bvh
