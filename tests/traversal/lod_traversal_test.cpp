// The extension inside the traversal (docs/traversal.md §1, docs/architecture.md §5): fetches never
// grow with the angle, proxies are conservative, emitters are never approximated, any-hit proxies
// lie on their box, and a stack overflow is detected.
#include <gtest/gtest.h>

#include <cmath>

#include "bvh_layout.h"
#include "bvhsim/traversal/material_sampling.h"
#include "traversal_fixture.h"

namespace bvhsim::traversal::test {
namespace {

// The triangle node pointers of a subtree (walks the image).
void subtree_triangles(std::span<const uint32_t> image, uint32_t node, std::vector<uint32_t>& out) {
    if (bvh_is_triangle_type(bvh_node_type(node))) {
        out.push_back(node);
        return;
    }
    const uint64_t word = bvh_node_byte_offset(node) / 4;
    for (uint32_t i = 0; i < 4; ++i)
        if (image[word + i] != BVH_INVALID_NODE) subtree_triangles(image, image[word + i], out);
}

// The nearest exact hit (t > 0) among a subtree's triangles, by the baseline instruction.
float nearest_exact_hit(const BuiltScene& built, uint32_t node, const BvhTraversalRay& query) {
    std::vector<uint32_t> triangles;
    subtree_triangles(built.image.words, node, triangles);
    const BvhRay ray = bvh_traversal_operands(&query);
    BvhDescriptor desc = bvh_descriptor_default(built.image.words.size() / 16 - 1);
    float nearest = INFINITY;
    for (uint32_t triangle : triangles) {
        const auto r = isa::image_bvh_intersect_ray(built.image.words, desc, {triangle, ray});
        const float t = bvh_as_f32(r.result[0]) / bvh_as_f32(r.result[1]);
        if (t > 0.0f && t < nearest) nearest = t;
    }
    return nearest;
}

struct SubtreeBox {
    glm::vec3 min{INFINITY}, max{-INFINITY};
};
SubtreeBox triangle_bounds(const BuiltScene& built, const traversal::TriangleRange& range) {
    SubtreeBox box;
    for (uint32_t i = range.first; i < range.first + range.count; ++i)
        for (int corner = 0; corner < 3; ++corner) {
            const glm::vec3 p = built.scene.vertex(built.image.triangle_order[i], corner);
            box.min = glm::min(box.min, p);
            box.max = glm::max(box.max, p);
        }
    return box;
}

class LodTraversal : public ::testing::TestWithParam<std::string> {};

TEST_P(LodTraversal, FetchesNeverGrowWithTheAngle) {
    const BuiltScene& built = built_scene(GetParam());
    std::vector<TraversalResult> results;
    for (float angle : {0.0f, 5.0f, 10.0f, 20.0f, 30.0f, 45.0f})
        results.push_back(trace("cpu", built, ao_batch(built, angle, 0.3f)));
    // The same AO rays (same origins and directions) at each angle: a larger cone accepts a
    // superset of boxes, every accepted box ends its subtree at a distance <= any hit inside
    // it, so the ray's extent is never longer and it visits a subset of the nodes.
    for (size_t k = 1; k < results.size(); ++k) {
        for (size_t i = 0; i < results[k].counters.size(); ++i) {
            const auto& wide = results[k].counters[i];
            const auto& narrow = results[k - 1].counters[i];
            ASSERT_LE(wide.box_fetches + wide.tri_fetches, narrow.box_fetches + narrow.tri_fetches)
                << "ray " << i;
            ASSERT_LE(wide.tri_fetches, narrow.tri_fetches) << "ray " << i;
        }
    }
    if (GetParam() != "single_triangle") {  // AO rays leave a lone triangle: nothing to save
        EXPECT_LT(total(results.back().counters).iterations,
                  total(results.front().counters).iterations)
            << "a 45 degree cone must save work on " << GetParam();
    }
}

TEST_P(LodTraversal, ProxiesAreConservativeAndNeverEmissive) {
    const BuiltScene& built = built_scene(GetParam());
    auto rays = random_batch(built, 3000, 11, std::tan(0.5f));  // closest-hit, ~28.6 degrees
    const TraversalResult result = trace("cpu", built, rays);
    size_t proxies = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
        const BvhTraversalHit& hit = result.hits[i];
        if (hit.kind != BVH_HIT_PROXY) continue;
        ++proxies;
        // Conservative: never behind the nearest exact hit among its own triangles.
        EXPECT_LE(hit.t, nearest_exact_hit(built, hit.node, rays[i])) << "ray " << i;
        const traversal::TriangleRange range = traversal::proxy_range(built.image.words, hit.node);
        for (uint32_t k = range.first; k < range.first + range.count; ++k)
            ASSERT_EQ(built.image.emissive[k], 0u)
                << "an emissive subtree was approximated (ray " << i << ")";
    }
    RecordProperty("proxies", static_cast<int>(proxies));
    if (GetParam() != "single_triangle") {
        EXPECT_GT(proxies, 0u);
    }
}

TEST_P(LodTraversal, AnyHitProxiesLieOnTheirBox) {
    const BuiltScene& built = built_scene(GetParam());
    const auto rays = ao_batch(built, 30.0f, 0.3f);
    const TraversalResult result = trace("cpu", built, rays);
    for (size_t i = 0; i < rays.size(); ++i) {
        const BvhTraversalHit& hit = result.hits[i];
        if (hit.kind != BVH_HIT_PROXY) continue;
        ASSERT_LT(hit.t, rays[i].extent);
        // The reported point lies on the (slightly grown) box of the subtree's triangles:
        // the box was hit, the ray is not reporting empty space outside it.
        const SubtreeBox box =
            triangle_bounds(built, traversal::proxy_range(built.image.words, hit.node));
        const float slack = 1e-4f * built.size;
        for (int a = 0; a < 3; ++a) {
            const float p = rays[i].origin[a] + hit.t * rays[i].dir[a];
            EXPECT_GE(p, box.min[a] - slack) << "ray " << i;
            EXPECT_LE(p, box.max[a] + slack) << "ray " << i;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(TestScenes, LodTraversal,
                         ::testing::Values("cornell", "torus", "leaves", "single_triangle"));

TEST(LodTraversalStack, OverflowIsDetectedAndCounted) {
    const BuiltScene& built = built_scene("deep");
    const auto rays = random_batch(built, 500, 3);
    const TraversalResult small = trace("cpu", built, rays, false, 2);
    EXPECT_GT(total(small.counters).stack_overflows, 0u) << "a 2-entry stack must overflow";
    EXPECT_LE(total(small.counters).stack_peak, 2u);
    const TraversalResult full = trace("cpu", built, rays);
    std::printf("deep scene: stack peak %u of %u, overflows %llu\n",
                total(full.counters).stack_peak, BVH_TRAVERSAL_STACK_CAPACITY,
                static_cast<unsigned long long>(total(full.counters).stack_overflows));
    if (total(full.counters).stack_overflows == 0) {
        // Without overflow the result is exact; with overflow it may not be, and it is flagged.
        for (size_t i = 0; i < rays.size(); ++i)
            if (small.counters[i].stack_overflows == 0) {
                EXPECT_EQ(small.hits[i].t, full.hits[i].t);
            }
    }
}

}  // namespace
}  // namespace bvhsim::traversal::test
