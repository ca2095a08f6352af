#include "traversal_fixture.h"

namespace bvhsim::traversal::test {

std::vector<BvhTraversalRay> random_batch(const BuiltScene& built, size_t count, uint32_t seed,
                                          float lod_tan) {
    const scene::Bounds bounds = scene::scene_bounds(built.scene);
    std::vector<BvhTraversalRay> rays;
    for (size_t i = 0; i < count; ++i) {
        traversal::RandomKey key{seed, static_cast<uint32_t>(i), 0, 0};
        glm::vec3 from, to;
        for (int a = 0; a < 3; ++a) {
            from[a] =
                bounds.min[a] + traversal::random_float(key, a) * (bounds.max[a] - bounds.min[a]);
            to[a] = bounds.min[a] +
                    traversal::random_float(key, 3 + a) * (bounds.max[a] - bounds.min[a]);
        }
        BvhTraversalRay ray{};
        const glm::vec3 dir = glm::normalize(to - from);
        for (int a = 0; a < 3; ++a) {
            ray.origin[a] = from[a];
            ray.dir[a] = dir[a];
        }
        ray.extent = INFINITY;
        ray.lod_tan = lod_tan;
        ray.flags = lod_tan > 0.0f ? BVH_RAY_LOD : 0u;
        rays.push_back(ray);
    }
    return rays;
}

}  // namespace bvhsim::traversal::test
