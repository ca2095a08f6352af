// The baseline's nearest hits against Embree's rtcIntersect1 on the same rays and triangles
// (docs/architecture.md §5): the same triangle, or the same distance within 1e-5 relative; the
// only disagreements allowed are rays that graze an edge (a barycentric within 1e-4 of 0 on
// either side), counted and bounded.
#include <gtest/gtest.h>

#include <cmath>

#include "bvhsim/traversal/embree_tracer.h"
#include "traversal_fixture.h"

namespace bvhsim::traversal::test {
namespace {

constexpr float kDistanceTolerance = 1e-5f;  // relative
constexpr float kEdgeTolerance = 1e-4f;      // barycentric distance to an edge

bool near_edge(float u, float v) {
    return u < kEdgeTolerance || v < kEdgeTolerance || 1.0f - u - v < kEdgeTolerance;
}

struct Agreement {
    size_t rays = 0, same_triangle = 0, same_distance = 0, both_miss = 0, grazing = 0,
           unexplained = 0;
};

Agreement compare_closest(const BuiltScene& built, std::span<const BvhTraversalRay> rays) {
    traversal::EmbreeTracer embree(built.scene);
    const TraversalResult ours = trace("cpu", built, rays);
    Agreement a;
    for (size_t i = 0; i < rays.size(); ++i) {
        const BvhTraversalHit& hit = ours.hits[i];
        const traversal::EmbreeHit theirs = embree.intersect(rays[i]);
        ++a.rays;
        const bool we_hit = hit.kind == BVH_HIT_TRIANGLE, they_hit = std::isfinite(theirs.t);
        if (!we_hit && !they_hit) {
            ++a.both_miss;
        } else if (we_hit && they_hit &&
                   built.image.triangle_order[hit.primitive] == theirs.triangle) {
            ++a.same_triangle;
            EXPECT_NEAR(hit.t, theirs.t, kDistanceTolerance * theirs.t) << "ray " << i;
        } else if (we_hit && they_hit &&
                   std::fabs(hit.t - theirs.t) <= kDistanceTolerance * theirs.t) {
            ++a.same_distance;
        } else if ((we_hit && near_edge(hit.u, hit.v)) ||
                   (they_hit && near_edge(theirs.u, theirs.v))) {
            ++a.grazing;
        } else {
            ++a.unexplained;
            ADD_FAILURE() << "ray " << i << ": bvhsim t " << hit.t << " (kind " << hit.kind
                          << "), Embree t " << theirs.t;
        }
    }
    return a;
}

class EmbreeAgreement : public ::testing::TestWithParam<std::string> {};

TEST_P(EmbreeAgreement, NearestHitsAgreeExceptGrazingRays) {
    const BuiltScene& built = built_scene(GetParam());
    auto rays = camera_batch(built, 96, 72);
    const auto random = random_batch(built, 10000, 21);
    rays.insert(rays.end(), random.begin(), random.end());
    const Agreement a = compare_closest(built, rays);
    std::printf(
        "%s: %zu rays: %zu same triangle, %zu same distance, %zu both miss, %zu grazing, %zu "
        "unexplained\n",
        GetParam().c_str(), a.rays, a.same_triangle, a.same_distance, a.both_miss, a.grazing,
        a.unexplained);
    EXPECT_EQ(a.unexplained, 0u);
    EXPECT_LE(a.grazing, a.rays / 1000) << "more than 0.1 % of rays disagree at edges";
}

TEST_P(EmbreeAgreement, OcclusionAgreesExceptGrazingRays) {
    const BuiltScene& built = built_scene(GetParam());
    const auto rays = ao_batch(built, 0.0f, 0.3f);
    traversal::EmbreeTracer embree(built.scene);
    const TraversalResult ours = trace("cpu", built, rays);
    size_t disagreements = 0;
    for (size_t i = 0; i < rays.size(); ++i)
        disagreements += (ours.hits[i].kind != BVH_HIT_NONE) != embree.occluded(rays[i]);
    EXPECT_LE(disagreements, rays.size() / 1000 + 1) << "of " << rays.size() << " AO rays";
}

INSTANTIATE_TEST_SUITE_P(TestScenes, EmbreeAgreement,
                         ::testing::Values("cornell", "torus", "leaves", "single_triangle",
                                           "loft"));

}  // namespace
}  // namespace bvhsim::traversal::test
