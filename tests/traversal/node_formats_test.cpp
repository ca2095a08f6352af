// The amdvlk node formats (docs/bvh_formats.md) on the traversal: paired triangles and box16
// nodes give the same nearest hits as the radv image, the cpu and opencl backends agree bit for
// bit on it, and the LOD extension accepts box16 children but never one over an emitter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "bvhsim/bvh/bvh_statistics.h"
#include "bvhsim/bvh/bvh_validator.h"
#include "bvhsim/traversal/material_sampling.h"
#include "traversal_fixture.h"

namespace bvhsim::traversal::test {
namespace {

bool same_bits(const TraversalResult& a, const TraversalResult& b) {
    return a.hits.size() == b.hits.size() &&
           std::memcmp(a.hits.data(), b.hits.data(), a.hits.size() * sizeof(BvhTraversalHit)) ==
               0 &&
           std::memcmp(a.counters.data(), b.counters.data(),
                       a.counters.size() * sizeof(BvhRayCounters)) == 0 &&
           a.stream_offsets == b.stream_offsets && a.stream_pointers == b.stream_pointers;
}

std::vector<BvhTraversalRay> with_lod(std::vector<BvhTraversalRay> rays, float tan) {
    for (auto& ray : rays) {
        ray.lod_tan = tan;
        ray.flags |= BVH_RAY_LOD;
    }
    return rays;
}

// How close two images' nearest hits must be: bit for bit, or (a rotated pair's triangle is
// tested from another vertex, docs/bvh_formats.md) up to rounding.
enum class Match { kBits, kRounding };

bool close(float a, float b, float relative) {
    if (a == b) return true;  // misses: both infinite
    return std::fabs(a - b) <= relative * std::max(1.0f, std::max(std::fabs(a), std::fabs(b)));
}

bool same_hit(const BvhTraversalHit& a, const BvhTraversalHit& b, Match match) {
    if (match == Match::kBits)
        return std::memcmp(&a.t, &b.t, 4) == 0 && std::memcmp(&a.u, &b.u, 4) == 0 &&
               std::memcmp(&a.v, &b.v, 4) == 0 && a.face == b.face;
    // A few ulps of t (the products start from another vertex). The barycentrics are ratios
    // of differences of products, rounded at the scale of the coordinates, so on a thin
    // triangle their rounding is the coordinates' ulp over the triangle's width: 1e-3 (the
    // loft's worst camera ray differs by 1.2e-4).
    return close(a.t, b.t, 4e-6f) && std::fabs(a.u - b.u) <= 1e-3f &&
           std::fabs(a.v - b.v) <= 1e-3f && a.face == b.face;
}

// The nearest hit's distance, scene triangle, barycentrics and face: all but the node pointer
// and the BVH-order index, which differ between the formats' trees. Under kRounding a ray
// through a shared edge may take the triangle on its other side (at the same t up to rounding)
// or slip between them (an edge crack of the non-watertight test): at most 1 in 500 rays.
void expect_same_hits(const BuiltScene& radv_scene, const TraversalResult& radv,
                      const BuiltScene& amdvlk_scene, const TraversalResult& amdvlk,
                      const std::string& label, Match match = Match::kBits) {
    ASSERT_EQ(radv.hits.size(), amdvlk.hits.size());
    size_t differing = 0, ties = 0, cracks = 0;
    for (size_t i = 0; i < radv.hits.size(); ++i) {
        const BvhTraversalHit& a = radv.hits[i];
        const BvhTraversalHit& b = amdvlk.hits[i];
        if (a.kind != b.kind && match == Match::kRounding) {
            ++cracks;
            continue;
        }
        const bool triangle = a.kind == BVH_HIT_TRIANGLE && b.kind == BVH_HIT_TRIANGLE;
        const uint32_t ta = triangle ? radv_scene.image.triangle_order[a.primitive] : 0;
        const uint32_t tb = triangle ? amdvlk_scene.image.triangle_order[b.primitive] : 0;
        const bool same_t =
            a.kind == b.kind &&
            (match == Match::kBits ? std::memcmp(&a.t, &b.t, 4) == 0 : close(a.t, b.t, 4e-6f));
        // Two triangles at the same t (a shared edge or vertex, coplanar overlaps): the
        // traversal keeps the first it visits, and the trees visit them in another order.
        if (same_t && ta != tb) {
            ++ties;
            continue;
        }
        const bool same = a.kind == b.kind && same_hit(a, b, match);
        if (!same && differing++ < 3)
            ADD_FAILURE() << label << " ray " << i << ": t " << a.t << " vs " << b.t << ", u "
                          << a.u << " vs " << b.u << ", triangle " << ta << " vs " << tb;
    }
    EXPECT_EQ(differing, 0u) << label;
    EXPECT_LE(ties, radv.hits.size() / 50) << label << ": too many ties to be ties";
    EXPECT_LE(cracks, radv.hits.size() / 500) << label << ": too many hit/miss changes";
}

class NodeFormats : public ::testing::TestWithParam<std::string> {};

TEST_P(NodeFormats, PairedAndBox16GiveTheSameCameraHits) {
    const BuiltScene& radv = built_scene(GetParam());
    const BuiltScene& amdvlk = built_scene(GetParam(), bvh::amdvlk_format());
    bvh::check_node_image(amdvlk.image, &amdvlk.scene);
    const auto rays = camera_batch(radv, 96, 64);
    const TraversalResult exact = trace("cpu", radv, rays);
    // amdvlk rotates paired triangles: the same hits up to rounding.
    expect_same_hits(radv, exact, amdvlk, trace("cpu", amdvlk, rays), GetParam(), Match::kRounding);
    // Unrotated pairs are tested on their own vertex order: the same bits, under either
    // collapse.
    for (bvh::WideCollapse collapse : {bvh::WideCollapse::kWidest, bvh::WideCollapse::kDense}) {
        bvh::NodeFormat pairs_only;
        pairs_only.triangle_pairs = true;
        pairs_only.collapse = collapse;
        const BuiltScene& paired = built_scene(GetParam(), pairs_only);
        expect_same_hits(radv, exact, paired, trace("cpu", paired, rays),
                         GetParam() + " " + bvh::format_name(pairs_only));
    }
}

// A pair is one child slot, its type 1 pointer; the loop tests its triangle 1, then its
// triangle 0 (gpurt TraceRay1_1.hlsl), unless an any-hit ray stops at triangle 1. So in every
// stream a type 1 entry is followed by its node's type 0 entry or ends an any-hit ray on that
// hit, and each triangle instruction is one stream entry.
void expect_pairs_issued_in_turn(const BuiltScene& built, const std::vector<BvhTraversalRay>& rays,
                                 size_t* pairs) {
    const TraversalResult result = trace("cpu", built, rays, true);
    for (size_t r = 0; r < rays.size(); ++r) {
        const uint64_t begin = result.stream_offsets[r], end = result.stream_offsets[r + 1];
        uint32_t triangles = 0;
        for (uint64_t k = begin; k < end; ++k) {
            const uint32_t node = result.stream_pointers[k];
            triangles += bvh_is_triangle_type(bvh_node_type(node)) ? 1u : 0u;
            if (!bvh_is_pair_pointer(node)) continue;
            ++*pairs;
            if (k + 1 == end) {
                EXPECT_TRUE((rays[r].flags & BVH_RAY_ANY_HIT) && result.hits[r].node == node)
                    << "ray " << r << ": a pair's triangle 0 was skipped";
                continue;
            }
            EXPECT_EQ(result.stream_pointers[k + 1], bvh_pair_triangle_0(node)) << "ray " << r;
        }
        EXPECT_EQ(triangles, result.counters[r].tri_fetches) << "ray " << r;
    }
}

TEST_P(NodeFormats, APairsTriangleZeroFollowsItsTriangleOne) {
    const BuiltScene& built = built_scene(GetParam(), bvh::amdvlk_format());
    size_t pairs = 0;
    expect_pairs_issued_in_turn(built, camera_batch(built, 48, 32), &pairs);
    expect_pairs_issued_in_turn(built, ao_batch(built, 0.0f, 0.2f, 48, 32), &pairs);
    if (bvh::measure_bvh(built.image.words, {}, built.image.range_table_offset).paired_nodes > 0)
        EXPECT_GT(pairs, 0u) << GetParam();
}

TEST_P(NodeFormats, BackendsAgreeOnAmdvlk) {
    if (backend_names().size() < 2) GTEST_SKIP() << "built without OpenCL";
    std::string why_not;
    if (!opencl_available(&why_not)) GTEST_SKIP() << "no OpenCL platform: " << why_not;
    const BuiltScene& built = built_scene(GetParam(), bvh::amdvlk_format());
    for (const auto& rays :
         {camera_batch(built, 32, 24), random_batch(built, 1500, 5),
          random_batch(built, 1500, 6, 0.176f), ao_batch(built, 30.0f, 0.2f, 32, 24),
          with_lod(camera_batch(built, 32, 24), 0.05f)}) {
        const TraversalResult cpu = trace("cpu", built, rays, true);
        const TraversalResult ocl = trace("opencl", built, rays, true);
        EXPECT_TRUE(same_bits(cpu, ocl)) << GetParam();
    }
}

INSTANTIATE_TEST_SUITE_P(TestScenes, NodeFormats,
                         ::testing::Values("cornell", "torus", "leaves", "single_triangle", "deep",
                                           "loft"));

// A proxy's triangle range: box32 bytes 112..119, a box16 child's range record.
bool range_has_emitter(const BuiltScene& built, uint32_t child) {
    const traversal::TriangleRange range =
        traversal::proxy_range(built.image.words, child, built.image.range_table_offset);
    for (uint32_t t = range.first; t < range.first + range.count; ++t)
        if (built.image.emissive[t]) return true;
    return false;
}

TEST(NodeFormatsLod, Box16ChildrenAreAcceptedButNeverOverAnEmitter) {
    bvh::NodeFormat all_box16;
    all_box16.box16 = bvh::Box16Mode::kAll;
    for (const char* name : {"cornell", "loft"}) {
        const BuiltScene& built = built_scene(name, all_box16);
        size_t box16_proxies = 0, proxies = 0;
        for (float tan : {0.1f, 0.6f, 2.0f}) {
            const auto rays = random_batch(built, 3000, 17, tan);
            const TraversalResult result = trace("cpu", built, rays);
            for (const BvhTraversalHit& hit : result.hits) {
                if (hit.kind != BVH_HIT_PROXY) continue;
                ++proxies;
                box16_proxies += bvh_node_type(hit.node) == BVH_NODE_BOX16;
                EXPECT_FALSE(range_has_emitter(built, hit.node)) << name;
                const traversal::TriangleRange range = traversal::proxy_range(
                    built.image.words, hit.node, built.image.range_table_offset);
                EXPECT_GT(range.count, 0u);
            }
        }
        EXPECT_GT(proxies, 0u) << name;
        EXPECT_GT(box16_proxies, 0u) << name << ": no box16 child was ever accepted";
    }
}

// The image with emitters keeps the nodes above them box32 (their masks need box32's bytes).
TEST(NodeFormatsLod, EmittersStayUnderBox32) {
    bvh::NodeFormat all_box16;
    all_box16.box16 = bvh::Box16Mode::kAll;
    const BuiltScene& built = built_scene("cornell", all_box16);
    size_t emitters = 0;
    for (uint8_t e : built.image.emissive) emitters += e;
    ASSERT_GT(emitters, 0u);
    std::vector<uint32_t> stack = {BVH_NODE_BOX32};
    while (!stack.empty()) {
        const uint32_t node = stack.back();
        stack.pop_back();
        const uint64_t w = bvh_node_byte_offset(node) / 4;
        for (int i = 0; i < 4; ++i) {
            const uint32_t child = built.image.words[w + i];
            if (child == BVH_INVALID_NODE || !bvh_is_box_type(bvh_node_type(child))) continue;
            if (bvh_node_type(child) == BVH_NODE_BOX16)
                EXPECT_FALSE(range_has_emitter(built, child));
            stack.push_back(child);
        }
    }
}

}  // namespace
}  // namespace bvhsim::traversal::test
