// triangle_pair_fit.h: when two triangles fit one triangle node, and how their vertices are
// stored there (docs/bvh_formats.md "Paired triangle nodes").
//
// A triangle node's type 0 tests (V0, V1, V2) and type 1 tests (V1, V3, V2) (RRA
// triangle_node.cpp, gpurt TriangleNode1_0.hlsli), so a pair shares the edge V1-V2. Triangle a
// (type 0) is stored rotated by r0: (V0, V1, V2) = (a[r0], a[r0 + 1], a[r0 + 2]) (indices mod
// 3); triangle b (type 1) by r1: (V1, V3, V2) = (b[r1], b[r1 + 1], b[r1 + 2]). A rotation is
// cyclic, so it keeps the winding and the front face; the ID byte of the triangle's type gives
// the instruction the sources of its original barycentrics (rotation_id_byte).
#pragma once

#include <cstdint>
#include <cstring>

#include <glm/vec3.hpp>

namespace bvhsim::bvh {

struct PairFit {
    bool fits = false;
    int first_rotation = 0;   ///< r0, of the type 0 triangle
    int second_rotation = 0;  ///< r1, of the type 1 triangle
};

inline bool same_vertex_bits(const glm::vec3& a, const glm::vec3& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

/// Whether a (as type 0) and b (as type 1) fit one node, bit for bit on the shared vertices;
/// the first fit in (r0, r1) order, so an unrotated fit is preferred. Without `rotated` only
/// r0 = r1 = 0: b's first and third vertices are a's second and third.
inline PairFit fit_pair(const glm::vec3 a[3], const glm::vec3 b[3], bool rotated) {
    const int rotations = rotated ? 3 : 1;
    for (int r0 = 0; r0 < rotations; ++r0)
        for (int r1 = 0; r1 < rotations; ++r1)
            if (same_vertex_bits(b[r1], a[(r0 + 1) % 3]) &&
                same_vertex_bits(b[(r1 + 2) % 3], a[(r0 + 2) % 3]))
                return {true, r0, r1};
    return {};
}

/// The triangle ID byte of a triangle stored rotated by r: its low two bits name the stored
/// vertex weight that is the original vertex 1's barycentric (I), the next two vertex 2's (J)
/// (RDNA2 ISA guide, the triangle node's ID field; rotation 0 gives the identity swizzle 9).
inline std::uint32_t rotation_id_byte(int r) {
    const std::uint32_t i = static_cast<std::uint32_t>((4 - r) % 3);
    const std::uint32_t j = static_cast<std::uint32_t>((5 - r) % 3);
    return i | (j << 2);
}

}  // namespace bvhsim::bvh
