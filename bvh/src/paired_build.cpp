// paired_build.cpp: see paired_build.h.
#include "paired_build.h"

#include "triangle_pair_fit.h"

#include <algorithm>
#include <cstring>

namespace bvhsim::bvh {

namespace {

// A directed edge's hash: the bits of its two vertices, mixed (SplitMix64's finaliser). Equal
// edges have equal hashes; a candidate with an equal hash is then compared bit for bit.
std::uint64_t edge_hash(const glm::vec3& from, const glm::vec3& to) {
    std::uint32_t bits[6];
    std::memcpy(bits, &from, 12);
    std::memcpy(bits + 3, &to, 12);
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (std::uint32_t word : bits) {
        h ^= word;
        h *= 0xbf58476d1ce4e5b9ull;
        h ^= h >> 31;
    }
    h *= 0x94d049bb133111ebull;
    return h ^ (h >> 29);
}

// A triangle b as a second (type 1) triangle stored from vertex r1 (triangle_pair_fit.h),
// under the hash of its V1 = b[r1] and V2 = b[r1 + 2].
struct SecondEntry {
    std::uint64_t hash;
    std::uint32_t triangle;
    std::uint32_t rotation;
    bool operator<(const SecondEntry& other) const {
        if (hash != other.hash) return hash < other.hash;
        if (triangle != other.triangle) return triangle < other.triangle;
        return rotation < other.rotation;
    }
};

}  // namespace

std::vector<std::uint32_t> find_scene_pairs(const scene::Scene& scene, bool rotated) {
    const auto n = static_cast<std::uint32_t>(scene.triangle_count());
    const std::uint32_t rotations = rotated ? 3 : 1;
    std::vector<SecondEntry> seconds;
    seconds.reserve(static_cast<std::size_t>(n) * rotations);
    for (std::uint32_t t = 0; t < n; ++t)
        for (std::uint32_t r1 = 0; r1 < rotations; ++r1)
            seconds.push_back(
                {edge_hash(scene.vertex(t, r1), scene.vertex(t, (r1 + 2) % 3)), t, r1});
    std::sort(seconds.begin(), seconds.end());
    // Where each run of hashes with the same top bits starts (about four entries a run), so a
    // lookup reads one run instead of searching the whole array.
    int bucket_bits = 1;
    while ((std::size_t{1} << (bucket_bits + 2)) < seconds.size()) ++bucket_bits;
    const int shift = 64 - bucket_bits;
    std::vector<std::uint32_t> bucket_start((std::size_t{1} << bucket_bits) + 1, 0);
    for (const SecondEntry& entry : seconds) ++bucket_start[(entry.hash >> shift) + 1];
    for (std::size_t b = 1; b < bucket_start.size(); ++b) bucket_start[b] += bucket_start[b - 1];
    std::vector<std::uint32_t> partner(n, kUnpaired);
    for (std::uint32_t a = 0; a < n; ++a) {
        // a as the first (type 0) triangle from vertex r0: a second whose V1, V2 are a's
        // vertices r0 + 1, r0 + 2; the lowest-numbered free one, unrotated a first.
        for (std::uint32_t r0 = 0; r0 < rotations && partner[a] == kUnpaired; ++r0) {
            const glm::vec3 v1 = scene.vertex(a, (r0 + 1) % 3), v2 = scene.vertex(a, (r0 + 2) % 3);
            const std::uint64_t hash = edge_hash(v1, v2);
            const std::uint64_t bucket = hash >> shift;
            const auto end = seconds.begin() + bucket_start[bucket + 1];
            auto it = seconds.begin() + bucket_start[bucket];
            while (it != end && it->hash < hash) ++it;
            for (; it != end && it->hash == hash; ++it) {
                const std::uint32_t b = it->triangle;
                if (b == a || partner[b] != kUnpaired) continue;
                if (!same_vertex_bits(scene.vertex(b, it->rotation), v1) ||
                    !same_vertex_bits(scene.vertex(b, (it->rotation + 2) % 3), v2))
                    continue;
                partner[a] = b;
                partner[b] = a;
                break;
            }
        }
    }
    return partner;
}

BinaryBvh build_paired_binned_sah(const scene::Scene& scene, const BuildConfig& config) {
    const std::vector<std::uint32_t> partner = find_scene_pairs(scene, config.format.rotated_pairs);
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
