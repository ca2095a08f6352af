// The observed trace and the collector on a hand-built two-level BVH whose depth profile is worked
// out below, checked against Listing 1 itself (bvh_traverse) and against a tampered record.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "bvhsim/visits/run_visits.h"
#include "bvhsim/visits/visit_report.h"
#include "isa_model/isa_test_util.h"

namespace bvhsim::visits {
namespace {

// Root box32 at byte 0 with children A (byte 128) and B (byte 256), each a box32 over two
// triangles: A's are the two halves of the unit square x, y in [0, 1] at z = 5, B's the same
// square shifted to x in [2, 3].
constexpr uint32_t kA = 128, kB = 256, kTriangles = 384;

struct TwoLevelBvh {
    std::vector<uint32_t> words = std::vector<uint32_t>(640 / 4, 0u);

    void place(uint32_t byte, const std::vector<uint32_t>& node) {
        std::copy(node.begin(), node.end(), words.begin() + byte / 4);
    }

    void box_node(uint32_t byte, const std::vector<uint32_t>& children,
                  const std::vector<std::array<float, 6>>& boxes, uint32_t triangles) {
        std::vector<isa::test::Box> slots;
        std::array<uint32_t, 4> pointers{};
        for (size_t i = 0; i < boxes.size(); ++i) {
            slots.push_back(
                {{boxes[i][0], boxes[i][1], boxes[i][2]}, {boxes[i][3], boxes[i][4], boxes[i][5]}});
            pointers[i] = children[i];
        }
        std::vector<uint32_t> node = isa::test::box32_node(slots, pointers);
        node[BVH_BOX32_TRIANGLE_COUNT_WORD] = triangles;
        place(byte, node);
    }

    uint32_t triangle(uint32_t index, float x0, bool lower) {
        const uint32_t byte = kTriangles + 64 * index;
        std::vector<uint32_t> node =
            lower ? isa::test::triangle_node({x0, 0, 5}, {x0 + 1, 0, 5}, {x0, 1, 5})
                  : isa::test::triangle_node({x0 + 1, 0, 5}, {x0 + 1, 1, 5}, {x0, 1, 5});
        node[BVH_TRIANGLE_PRIMITIVE_WORD] = index;
        place(byte, node);
        return bvh_make_node_pointer(byte, 0);
    }

    TwoLevelBvh() {
        const std::array<float, 6> a{0, 0, 4.9f, 1, 1, 5.1f}, b{2, 0, 4.9f, 3, 1, 5.1f};
        const std::array<float, 6> square_a{0, 0, 5, 1, 1, 5}, square_b{2, 0, 5, 3, 1, 5};
        box_node(
            0,
            {bvh_make_node_pointer(kA, BVH_NODE_BOX32), bvh_make_node_pointer(kB, BVH_NODE_BOX32)},
            {a, b}, 4);
        box_node(kA, {triangle(0, 0, true), triangle(1, 0, false)}, {square_a, square_a}, 2);
        box_node(kB, {triangle(2, 2, true), triangle(3, 2, false)}, {square_b, square_b}, 2);
    }
};

BvhTraversalRay ray(float x, float y, float z, uint32_t flags = 0, float tan = 0.0f) {
    BvhTraversalRay r{};
    r.origin[0] = x;
    r.origin[1] = y;
    r.origin[2] = z;
    r.dir[2] = 1.0f;
    r.extent = 1000.0f;
    r.lod_tan = tan;
    r.flags = flags;
    return r;
}

struct Fixture {
    TwoLevelBvh bvh;
    TraceSetup setup;
    Fixture() {
        setup.memory = {bvh.words.data(), bvh.words.size(), nullptr, 0};
        setup.desc = bvh_descriptor_default(bvh.words.size() / 16 - 1);
        setup.root_diagonal = root_box_diagonal(setup.memory, setup.desc, BVH_NODE_BOX32);
    }
    // Listing 1's own record of the rays, as a backend or a trace holds it.
    struct Record {
        std::vector<BvhRayCounters> counters;
        std::vector<BvhTraversalHit> hits;
        std::vector<uint64_t> offsets{0};
        std::vector<uint32_t> pointers;
    };
    Record traverse(const std::vector<BvhTraversalRay>& rays) const {
        Record r;
        for (const auto& q : rays) {
            BvhTraversalHit hit;
            BvhRayCounters counters;
            uint32_t stream[64];
            bvh_traverse(&setup.memory, &setup.desc, BVH_NODE_BOX32, &q, 0, 64, stream, 64, &hit,
                         &counters);
            r.hits.push_back(hit);
            r.counters.push_back(counters);
            r.pointers.insert(r.pointers.end(), stream, stream + counters.iterations);
            r.offsets.push_back(r.pointers.size());
        }
        return r;
    }
    RunVisits collect(const std::vector<BvhTraversalRay>& rays, const std::string& type = "ao") {
        const Record r = traverse(rays);
        VisitCollector collector(setup, 1);
        collector.add_batch({type, 0, rays, r.counters, r.hits, r.offsets, r.pointers});
        return collector.take();
    }
};

TEST(VisitWalk, TwoLevelBvhDepthProfile) {
    Fixture f;
    // Ray 1 from below A: root (depth 0, holds the origin by definition), A (depth 1, entered
    // at t = 4.9, so outside), both of A's triangles (depth 2: their boxes are the whole
    // square). Ray 2 starts inside B's box on the triangles' plane: root, B (depth 1, origin
    // inside), B's two triangles (depth 2, t = 0 is no hit).
    const RunVisits run = f.collect({ray(0.25f, 0.25f, 0.0f), ray(2.5f, 0.5f, 5.0f)});
    ASSERT_EQ(run.by_depth.size(), 3u);
    EXPECT_EQ(run.by_depth[0].box_fetches, 2u);
    EXPECT_EQ(run.by_depth[0].origin_inside_fetches, 2u);
    EXPECT_EQ(run.by_depth[1].box_fetches, 2u);
    EXPECT_EQ(run.by_depth[1].origin_inside_fetches, 1u);
    EXPECT_EQ(run.by_depth[1].tri_fetches, 0u);
    EXPECT_EQ(run.by_depth[2].box_fetches, 0u);
    EXPECT_EQ(run.by_depth[2].tri_fetches, 4u);
    EXPECT_EQ(run.box_fetches, 4u);
    EXPECT_EQ(run.tri_fetches, 4u);
    ASSERT_EQ(run.rays.size(), 2u);
    EXPECT_EQ(run.rays[0].hit, 1u);
    EXPECT_EQ(run.rays[1].hit, 0u);
    EXPECT_EQ(run.nodes.at(BVH_NODE_BOX32).fetches, 2u);
    EXPECT_EQ(run.nodes.at(bvh_make_node_pointer(kA, BVH_NODE_BOX32)).depth, 1u);
    // A's box: diagonal sqrt(1 + 1 + 0.2^2).
    EXPECT_NEAR(run.nodes.at(bvh_make_node_pointer(kA, BVH_NODE_BOX32)).diagonal, std::sqrt(2.04f),
                1e-5f);
    EXPECT_NEAR(f.setup.root_diagonal, std::sqrt(9.0f + 1.0f + 0.04f), 1e-5f);
}

TEST(VisitWalk, AcceptedProxyAtDepthOneWithItsRatio) {
    Fixture f;
    // From z = -100 with tan 0.5: A's diagonal 1.428 < 2 * 105 * 0.5, so A is accepted below
    // the root (depth 1) and the walk ends after one fetch; B is never hit.
    const RunVisits run = f.collect({ray(0.5f, 0.5f, -100.0f, BVH_RAY_LOD, 0.5f)});
    ASSERT_EQ(run.accepted.size(), 1u);
    EXPECT_EQ(run.proxies, 1u);
    EXPECT_EQ(run.box_fetches, 1u);
    EXPECT_EQ(run.tri_fetches, 0u);
    const ProxyEvent& p = run.accepted[0];
    EXPECT_EQ(p.depth, 1u);
    EXPECT_EQ(p.node, bvh_make_node_pointer(kA, BVH_NODE_BOX32));
    EXPECT_NEAR(p.diagonal, std::sqrt(2.04f), 1e-5f);
    EXPECT_NEAR(p.distance, std::sqrt(0.0f + 0.0f + 105.0f * 105.0f), 1e-3f);
    EXPECT_NEAR(p.ratio, std::sqrt(2.04f) / 105.0f, 1e-6f);
    EXPECT_TRUE(std::isnan(p.parent_ratio)) << "the root has no parent test";
    ASSERT_EQ(run.by_depth.size(), 2u);
    EXPECT_EQ(run.by_depth[1].proxies, 1u);
    EXPECT_EQ(run.rays[0].hit, 1u);
    EXPECT_EQ(triangles_under(f.setup.memory, p.node), 2u);
    EXPECT_EQ(triangles_under(f.setup.memory, BVH_NODE_BOX32), 4u);
}

// The coverage proxy (docs/lod_policies.md §6) on the ray that accepts A: with every coverage
// full it accepts what the paper accepts and passes nothing by; with every coverage 0 it accepts
// nothing and passes A by. Either way the root's coverage-table read is a stream entry counted at
// depth 0 and fetches no node.
TEST(VisitWalk, CoverageProxyTestsMadeAcceptedAndPassedByDepth) {
    const uint32_t coverage_flags = BVH_RAY_LOD | (BVH_LOD_POLICY_COVERAGE << BVH_RAY_POLICY_SHIFT);
    const std::vector<BvhTraversalRay> paper_ray = {ray(0.5f, 0.5f, -100.0f, BVH_RAY_LOD, 0.5f)};
    std::vector<BvhTraversalRay> coverage_ray = {ray(0.5f, 0.5f, -100.0f, coverage_flags, 0.5f)};
    coverage_ray[0].lod_random = 12345u;
    Fixture f;
    const RunVisits paper = f.collect(paper_ray);
    const size_t table_words = f.bvh.words.size() / 16 * BVH_COVERAGE_WORDS_PER_SLOT;
    for (const uint32_t entry : {0x00ffffffu, 0u}) {
        std::vector<uint32_t> table(table_words, entry);
        f.setup.memory.coverage = table.data();
        f.setup.memory.coverage_word_count = table.size();
        const RunVisits run = f.collect(coverage_ray);
        ASSERT_EQ(run.by_depth.size(), 2u) << entry;
        EXPECT_EQ(run.by_depth[1].lod_tests, paper.by_depth[1].lod_tests) << entry;
        EXPECT_EQ(run.lod_tests, paper.lod_tests) << entry;
        EXPECT_EQ(run.by_depth[0].coverage_reads, 1u) << entry;
        EXPECT_EQ(run.coverage_reads, 1u) << entry;
        EXPECT_EQ(run.box_fetches, 1u) << "the read is no fetch";
        EXPECT_EQ(run.tri_fetches, 0u) << entry;
        EXPECT_EQ(run.nodes.size(), 1u) << "only the root was fetched";
        if (entry != 0u) {
            EXPECT_EQ(run.by_depth[1].proxies, paper.by_depth[1].proxies);
            EXPECT_EQ(paper.by_depth[1].proxies, 1u);
            EXPECT_EQ(run.proxy_passes, 0u);
            EXPECT_EQ(run.rays[0].hit, 1u);
        } else {
            EXPECT_EQ(run.proxies, 0u);
            EXPECT_EQ(run.by_depth[1].proxy_passes, 1u);
            EXPECT_EQ(run.proxy_passes, 1u);
            EXPECT_EQ(run.rays[0].hit, 0u) << "A passed by, B never hit";
        }
    }
    EXPECT_EQ(paper.coverage_reads, 0u);
    EXPECT_EQ(paper.proxy_passes, 0u);
}

TEST(VisitWalk, ATamperedRecordIsAMismatch) {
    Fixture f;
    const std::vector<BvhTraversalRay> rays = {ray(0.25f, 0.25f, 0.0f)};
    Fixture::Record r = f.traverse(rays);
    r.pointers[1] = bvh_make_node_pointer(kB, BVH_NODE_BOX32);
    VisitCollector collector(f.setup, 1);
    EXPECT_THROW(collector.add_batch({"ao", 0, rays, r.counters, r.hits, r.offsets, r.pointers}),
                 VisitMismatch);
    Fixture::Record counted = f.traverse(rays);
    counted.counters[0].box_fetches += 1;
    EXPECT_THROW(collector.add_batch({"ao", 0, rays, counted.counters, counted.hits,
                                      counted.offsets, counted.pointers}),
                 VisitMismatch);
}

TEST(VisitReport, OutcomesAndSavingsOfAPairedRun) {
    Fixture f;
    // Ray 1 hits A's triangles exactly and A's proxy with LOD; ray 2 misses in both (it
    // passes between A and B); so the saving (3 fetches) is all on a hit_both ray.
    const auto exact = f.collect({ray(0.5f, 0.25f, -100.0f), ray(1.5f, 0.5f, -100.0f)});
    const auto lod = f.collect({ray(0.5f, 0.25f, -100.0f, BVH_RAY_LOD, 0.5f),
                                ray(1.5f, 0.5f, -100.0f, BVH_RAY_LOD, 0.5f)});
    const auto report = visits_report(&exact, &lod, f.setup.memory, {});
    const auto& l = report["lod"];
    EXPECT_EQ(l["totals"]["box_fetches_saved"].get<int64_t>(), 1);  // A itself
    EXPECT_EQ(l["totals"]["tri_fetches_saved"].get<int64_t>(), 2);
    EXPECT_EQ(l["by_outcome"]["hit_both"]["box_fetches_saved"].get<int64_t>(), 1);
    EXPECT_EQ(l["by_outcome"]["hit_both"]["tri_fetches_saved"].get<int64_t>(), 2);
    EXPECT_EQ(l["by_outcome"]["miss_both"]["rays"].get<int>(), 1);
    EXPECT_EQ(l["by_outcome"]["miss_both"]["box_fetches_saved"].get<int64_t>(), 0);
    EXPECT_EQ(l["rays"]["changed_outcome"]["count"].get<int>(), 0);
    EXPECT_EQ(l["by_depth"][1]["box_fetches_saved"].get<int64_t>(), 1);
    EXPECT_EQ(l["by_depth"][2]["tri_fetches_saved"].get<int64_t>(), 2);
    EXPECT_EQ(l["hot_nodes"][0]["node"].get<std::string>(), "0x00000005");
    EXPECT_EQ(l["hot_nodes"][0]["fetches"].get<int>(), 2);
    EXPECT_EQ(l["hot_nodes"][0]["triangles"].get<int>(), 4);
    EXPECT_EQ(l["accepted"]["count"].get<int>(), 1);
    EXPECT_EQ(l["accepted"]["depth"]["p50"].get<double>(), 1.0);
}

TEST(VisitReport, AMissTurnedIntoAHitIsAChangedOutcome) {
    Fixture f;
    // A ray along +x just above the triangles' plane (z = 5.05, inside A's box slab) passes
    // over every triangle: the exact run misses; the cone accepts A's box on the way.
    BvhTraversalRay side{};
    side.origin[0] = -50.0f;
    side.origin[1] = 0.5f;
    side.origin[2] = 5.05f;  // above the triangles' plane, inside A's and B's slabs in z
    side.dir[0] = 1.0f;
    side.extent = 1000.0f;
    BvhTraversalRay cone = side;
    cone.flags = BVH_RAY_LOD;
    cone.lod_tan = 0.5f;
    const auto exact = f.collect({side});
    const auto lod = f.collect({cone});
    const auto report = visits_report(&exact, &lod, f.setup.memory, {});
    EXPECT_EQ(exact.rays[0].hit, 0u) << "the exact ray passes above the triangles";
    EXPECT_EQ(lod.rays[0].hit, 1u) << "the cone accepts A";
    const auto& changed = report["lod"]["rays"]["changed_outcome"];
    EXPECT_EQ(changed["miss_to_hit"].get<int>(), 1);
    EXPECT_EQ(changed["hit_to_miss"].get<int>(), 0);
    EXPECT_EQ(report["lod"]["by_outcome"]["miss_to_hit"]["rays"].get<int>(), 1);
    EXPECT_DOUBLE_EQ(report["lod"]["by_outcome"]["miss_to_hit"]["saving_share"].get<double>(), 1.0);
}

TEST(VisitReport, RaysThatAreNotTheSameQueryAreUnpaired) {
    Fixture f;
    const auto exact = f.collect({ray(0.25f, 0.25f, 0.0f)});
    const auto lod = f.collect({ray(0.26f, 0.25f, 0.0f, BVH_RAY_LOD, 0.1f)});
    const auto report = visits_report(&exact, &lod, f.setup.memory, {});
    EXPECT_EQ(report["lod"]["by_outcome"]["unpaired"]["rays"].get<int>(), 1);
    EXPECT_EQ(report["lod"]["rays"]["changed_outcome"]["unpaired"].get<int>(), 1);
}

}  // namespace
}  // namespace bvhsim::visits
