// aabb.h: the fp32 axis-aligned box the BVH code computes with. Min/max of fp32 vertex
// coordinates are exact, so boxes built from triangles contain them exactly (docs/instruction.md
// §14).
#pragma once

#include <algorithm>
#include <limits>

#include <glm/glm.hpp>

namespace bvhsim::bvh {

struct Aabb {
    glm::vec3 lo{std::numeric_limits<float>::infinity()};
    glm::vec3 hi{-std::numeric_limits<float>::infinity()};

    void extend(glm::vec3 point) {
        lo = glm::min(lo, point);
        hi = glm::max(hi, point);
    }
    void extend(const Aabb& other) {
        lo = glm::min(lo, other.lo);
        hi = glm::max(hi, other.hi);
    }
    bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
    /// Half the surface area (the SAH only uses ratios), in double so that tiny boxes do not
    /// underflow; 0 for an empty box.
    double half_area() const {
        if (empty()) return 0.0;
        const double dx = static_cast<double>(hi.x) - lo.x;
        const double dy = static_cast<double>(hi.y) - lo.y;
        const double dz = static_cast<double>(hi.z) - lo.z;
        return dx * dy + dy * dz + dz * dx;
    }
};

}  // namespace bvhsim::bvh
