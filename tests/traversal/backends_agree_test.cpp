// cpu and opencl backends: identical hits, counters and streams, bit for bit; the extension
// at a zero cone equals the baseline; determinism over thread counts (docs/traversal.md §1).
#include <gtest/gtest.h>

#include <cstring>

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

std::vector<BvhTraversalRay> with_lod(std::vector<BvhTraversalRay> rays, float tan,
                                      float width = 0.0f) {
    for (auto& ray : rays) {
        ray.lod_tan = tan;
        ray.lod_width = width;
        ray.flags |= BVH_RAY_LOD;
    }
    return rays;
}

// AO rays at `angle` under an acceptance policy (docs/lod_policies.md).
std::vector<BvhTraversalRay> ao_batch_with(const BuiltScene& built, float angle,
                                           const char* policy) {
    auto rays = ao_batch(built, angle, 0.2f, 32, 24);
    for (auto& ray : rays)
        traversal::apply_accept_policy(ray, traversal::parse_accept_policy(policy));
    return rays;
}

class BackendsAgree : public ::testing::TestWithParam<std::string> {};

TEST_P(BackendsAgree, CameraAoAndRandomRaysBaselineAndExtended) {
    if (backend_names().size() < 2) GTEST_SKIP() << "built without OpenCL";
    std::string why_not;
    if (!opencl_available(&why_not)) GTEST_SKIP() << "no OpenCL platform: " << why_not;
    const BuiltScene& built = built_scene(GetParam());
    std::vector<std::pair<std::string, std::vector<BvhTraversalRay>>> batches = {
        {"camera", camera_batch(built, 32, 24)},
        {"random", random_batch(built, 1500, 5)},
        {"random lod 10deg", random_batch(built, 1500, 6, 0.176f)},
    };
    for (float angle : {0.0f, 10.0f, 30.0f, 45.0f})
        batches.push_back({"ao " + std::to_string(angle), ao_batch(built, angle, 0.2f, 32, 24)});
    batches.push_back(
        {"camera lod width", with_lod(camera_batch(built, 32, 24), 0.05f, 0.01f * built.size)});
    for (const char* policy : {"dither:spread=0.5", "distance:at=entry", "distance:at=exit",
                               "coverage:miss=pass", "coverage:miss=descend"})
        batches.push_back({std::string("ao 30 ") + policy, ao_batch_with(built, 30.0f, policy)});
    for (const auto& [label, rays] : batches) {
        const TraversalResult cpu = trace("cpu", built, rays, true);
        const TraversalResult ocl = trace("opencl", built, rays, true);
        EXPECT_TRUE(same_bits(cpu, ocl)) << GetParam() << ": " << label;
        EXPECT_GT(total(cpu.counters).iterations, 0u) << label;
    }
}

// On a CPU device the opencl backend gives each work item a run of consecutive rays (one ray
// for small batches, up to 64 for large ones, the last run shorter): every batch size around
// those runs' edges must still trace each ray once, into its own result.
TEST_P(BackendsAgree, EveryBatchSizeAroundTheWorkItemRuns) {
    if (backend_names().size() < 2) GTEST_SKIP() << "built without OpenCL";
    std::string why_not;
    if (!opencl_available(&why_not)) GTEST_SKIP() << "no OpenCL platform: " << why_not;
    const BuiltScene& built = built_scene(GetParam());
    const auto rays = random_batch(built, 4099, 11);
    for (size_t count : {size_t{1}, size_t{2}, size_t{31}, size_t{33}, size_t{64}, size_t{65},
                         size_t{127}, size_t{2047}, size_t{2049}, size_t{4099}}) {
        const std::span<const BvhTraversalRay> batch(rays.data(), count);
        const TraversalResult cpu = trace("cpu", built, batch, true);
        const TraversalResult ocl = trace("opencl", built, batch, true);
        EXPECT_TRUE(same_bits(cpu, ocl)) << GetParam() << ": " << count << " rays";
    }
}

TEST_P(BackendsAgree, ZeroConeExtendedEqualsBaseline) {
    const BuiltScene& built = built_scene(GetParam());
    for (const auto& rays : {camera_batch(built, 32, 24), random_batch(built, 1500, 9),
                             ao_batch(built, 0.0f, 0.2f, 32, 24)}) {
        const TraversalResult baseline = trace("cpu", built, rays, true);
        const TraversalResult extended = trace("cpu", built, with_lod(rays, 0.0f, 0.0f), true);
        EXPECT_TRUE(same_bits(baseline, extended)) << GetParam();
        EXPECT_EQ(total(extended.counters).proxies, 0u);
    }
}

TEST_P(BackendsAgree, DeterministicOverThreadCounts) {
    const BuiltScene& built = built_scene(GetParam());
    for (const char* policy : {"paper", "dither:spread=0.5", "distance:at=exit",
                               "coverage:miss=pass", "coverage:miss=descend"}) {
        const auto rays = ao_batch_with(built, 30.0f, policy);
        TraversalOptions options;
        options.record_streams = true;
        TraversalResult one, many;
        make_backend("cpu", 1)->trace(built.view(), rays, options, one);
        make_backend("cpu", 7)->trace(built.view(), rays, options, many);
        EXPECT_TRUE(same_bits(one, many)) << policy;
    }
}

// A zero spread is the paper's rule: the same hits, counters and streams on the same rays.
TEST_P(BackendsAgree, ZeroSpreadDitherTracesAsThePaper) {
    const BuiltScene& built = built_scene(GetParam());
    const TraversalResult paper = trace("cpu", built, ao_batch_with(built, 30.0f, "paper"), true);
    const TraversalResult dither =
        trace("cpu", built, ao_batch_with(built, 30.0f, "dither:spread=0"), true);
    EXPECT_TRUE(same_bits(paper, dither));
    if (total(paper.counters).proxies == 0u) GTEST_SKIP() << "no proxies in " << GetParam();
    const TraversalResult wide =
        trace("cpu", built, ao_batch_with(built, 30.0f, "dither:spread=1"), true);
    EXPECT_NE(total(wide.counters).proxies, total(paper.counters).proxies);
}

// The schedules (one ray at a time; four stepped in turn, on the cpu backend and on an OpenCL
// CPU device) give each ray the bits of its own traversal (the cpu backend's recording pass,
// one ray at a time), also for batches that leave lanes idle and for rays whose stack
// overflows.
TEST_P(BackendsAgree, InterleavedRaysGiveEachRaysOwnBits) {
    const BuiltScene& built = built_scene(GetParam());
    std::vector<std::string> backends{"cpu"};
    if (backend_names().size() > 1 && opencl_available()) backends.push_back("opencl");
    std::vector<std::pair<std::string, std::vector<BvhTraversalRay>>> batches = {
        {"camera", camera_batch(built, 32, 24)},
        {"random lod 10deg", random_batch(built, 1500, 6, 0.176f)},
        {"ao 30deg", ao_batch(built, 30.0f, 0.2f, 32, 24)},
        {"ao exact", ao_batch(built, 0.0f, 0.2f, 32, 24)},
    };
    for (size_t count : {1u, 2u, 3u, 5u, 257u, 4099u})
        batches.push_back({std::to_string(count) + " random rays", random_batch(built, count, 7)});
    for (const auto& [label, rays] : batches) {
        for (uint32_t stack_limit : {BVH_TRAVERSAL_STACK_CAPACITY, 2u}) {
            TraversalOptions options;
            options.stack_limit = stack_limit;
            options.record_streams = true;
            TraversalResult reference;
            make_backend("cpu", 2)->trace(built.view(), rays, options, reference);
            reference.stream_offsets.clear();
            reference.stream_pointers.clear();
            options.record_streams = false;
            for (const std::string& backend : backends) {
                auto traversal = make_backend(backend, 2);
                for (RayInterleaving interleaving :
                     {RayInterleaving::kOneRay, RayInterleaving::kRaysInFlight,
                      RayInterleaving::kAuto}) {
                    options.interleaving = interleaving;
                    TraversalResult result;
                    traversal->trace(built.view(), rays, options, result);
                    EXPECT_TRUE(same_bits(reference, result))
                        << GetParam() << ": " << backend << ", " << label << ", stack limit "
                        << stack_limit << ", schedule " << static_cast<int>(interleaving);
                }
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(TestScenes, BackendsAgree,
                         ::testing::Values("cornell", "torus", "leaves", "single_triangle"));

}  // namespace
}  // namespace bvhsim::traversal::test
