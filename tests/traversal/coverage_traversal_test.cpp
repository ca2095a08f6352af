// The coverage-aware LOD proxy in the traversal (docs/lod_policies.md §6): a full coverage
// table traces as the paper plus one coverage read per box node that drew; an empty one never
// hits a proxy (miss=pass passes them by, miss=descend traces exactly); the builder's table
// passes proxies by and the backends agree (backends_agree_test.cpp runs the policy too).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "bvhsim/timing/simulate.h"
#include "bvhsim/traversal/lod_accept_policy.h"
#include "traversal_fixture.h"

namespace bvhsim::traversal::test {
namespace {

// The built scene with every coverage entry replaced by `entry`.
BuiltScene with_coverage(const BuiltScene& built, uint32_t entry) {
    BuiltScene copy;
    copy.scene = built.scene;
    copy.image = built.image;
    copy.size = built.size;
    std::fill(copy.image.coverage.begin(), copy.image.coverage.end(), entry);
    return copy;
}

std::vector<BvhTraversalRay> ao_under(const BuiltScene& built, float angle, const char* policy) {
    auto rays = ao_batch(built, angle, 0.2f, 32, 24);
    for (auto& ray : rays) apply_accept_policy(ray, parse_accept_policy(policy));
    return rays;
}

TraversalResult trace_cpu(const BuiltScene& built, std::span<const BvhTraversalRay> rays) {
    TraversalOptions options;
    options.record_streams = true;
    TraversalResult result;
    make_backend("cpu", 1)->trace(built.view(), rays, options, result);
    return result;
}

bool same_hits(const TraversalResult& a, const TraversalResult& b) {
    return a.hits.size() == b.hits.size() &&
           std::memcmp(a.hits.data(), b.hits.data(), a.hits.size() * sizeof(BvhTraversalHit)) == 0;
}

std::vector<uint32_t> without_memory_reads(const std::vector<uint32_t>& stream) {
    std::vector<uint32_t> out;
    for (uint32_t p : stream)
        if (bvh_node_type(p) != BVH_MEMORY_READ_TYPE) out.push_back(p);
    return out;
}

TEST(CoverageTraversal, AFullTableTracesAsThePaperPlusItsCoverageReads) {
    const BuiltScene full = with_coverage(built_scene("leaves"), 0x00ffffffu);
    const TraversalResult paper = trace_cpu(full, ao_under(full, 30.0f, "paper"));
    for (const char* policy : {"coverage:miss=pass", "coverage:miss=descend"}) {
        const TraversalResult coverage = trace_cpu(full, ao_under(full, 30.0f, policy));
        ASSERT_TRUE(same_hits(paper, coverage)) << policy;
        const CounterTotals p = total(paper.counters), c = total(coverage.counters);
        ASSERT_GT(p.proxies, 0u) << "the scene must accept proxies at 30 degrees";
        EXPECT_EQ(c.proxies, p.proxies) << policy;
        EXPECT_EQ(c.box_fetches, p.box_fetches) << policy;
        uint64_t reads = 0, passes = 0;
        for (const BvhRayCounters& k : coverage.counters) {
            reads += k.coverage_reads;
            passes += k.proxy_passes;
        }
        EXPECT_EQ(passes, 0u);
        EXPECT_GT(reads, 0u);
        EXPECT_LE(reads, p.proxies) << "one read per box node that accepted, at most";
        EXPECT_EQ(c.iterations, p.iterations + reads);
        EXPECT_EQ(without_memory_reads(coverage.stream_pointers), paper.stream_pointers) << policy;
    }
}

TEST(CoverageTraversal, AnEmptyTableNeverHitsAProxy) {
    const BuiltScene empty = with_coverage(built_scene("leaves"), 0u);
    const TraversalResult pass = trace_cpu(empty, ao_under(empty, 30.0f, "coverage:miss=pass"));
    const TraversalResult descend =
        trace_cpu(empty, ao_under(empty, 30.0f, "coverage:miss=descend"));
    auto exact_rays = ao_under(empty, 30.0f, "paper");
    for (auto& ray : exact_rays) {  // the same rays without the extension
        ray.flags &= ~BVH_RAY_LOD;
        ray.lod_tan = ray.lod_width = 0.0f;
    }
    const TraversalResult exact = trace_cpu(empty, exact_rays);
    uint64_t passes = 0;
    for (const BvhRayCounters& k : pass.counters) passes += k.proxy_passes;
    EXPECT_EQ(total(pass.counters).proxies, 0u);
    EXPECT_GT(passes, 0u) << "miss=pass passes the accepted children by";
    for (const BvhTraversalHit& hit : pass.hits) ASSERT_NE(hit.kind, BVH_HIT_PROXY);
    // miss=descend descends into every accepted child: the exact traversal's hits.
    EXPECT_EQ(total(descend.counters).proxies, 0u);
    ASSERT_EQ(descend.hits.size(), exact.hits.size());
    for (size_t i = 0; i < exact.hits.size(); ++i) {
        EXPECT_EQ(descend.hits[i].kind, exact.hits[i].kind) << i;
        EXPECT_EQ(descend.hits[i].t, exact.hits[i].t) << i;
    }
    EXPECT_EQ(total(descend.counters).box_fetches, total(exact.counters).box_fetches);
}

TEST(CoverageTraversal, TheBuildersTablePassesSomeProxiesBy) {
    const BuiltScene& built = built_scene("leaves");
    ASSERT_EQ(built.image.coverage.size(), built.image.node_bytes() / 64 * 2);
    const TraversalResult paper = trace_cpu(built, ao_under(built, 30.0f, "paper"));
    const TraversalResult pass = trace_cpu(built, ao_under(built, 30.0f, "coverage:miss=pass"));
    uint64_t passes = 0;
    for (const BvhRayCounters& k : pass.counters) passes += k.proxy_passes;
    EXPECT_GT(passes, 0u);
    EXPECT_LT(total(pass.counters).proxies, total(paper.counters).proxies);
    // The same rays, the same bits: a policy's draws are a function of the ray and the child.
    EXPECT_TRUE(same_hits(pass, trace_cpu(built, ao_under(built, 30.0f, "coverage:miss=pass"))));
}

// The timing model charges the coverage reads: at the same accepts (a full table) the coverage
// policy's streams read the paper's nodes plus one range-read-like entry per drawing box node,
// so more range reads, more bytes and at least as many lines.
TEST(CoverageTraversal, TheTimingModelChargesTheCoverageReads) {
    const BuiltScene full = with_coverage(built_scene("leaves"), 0x00ffffffu);
    auto streams_of = [&](const char* policy) {
        const TraversalResult r = trace_cpu(full, ao_under(full, 30.0f, policy));
        timing::InstructionStreams s;
        s.offsets = r.stream_offsets;
        s.node_pointers = r.stream_pointers;
        s.lod = true;
        return s;
    };
    const timing::TimingReport paper =
        timing::simulate(streams_of("paper"), timing::TimingConfig{});
    const timing::TimingReport coverage =
        timing::simulate(streams_of("coverage:miss=pass"), timing::TimingConfig{});
    EXPECT_EQ(paper.range_reads, 0u);
    EXPECT_GT(coverage.range_reads, 0u);
    EXPECT_EQ(coverage.box_instructions, paper.box_instructions);
    EXPECT_GT(coverage.node_bytes, paper.node_bytes);
    EXPECT_GE(coverage.total_cycles, paper.total_cycles);
}

}  // namespace
}  // namespace bvhsim::traversal::test
