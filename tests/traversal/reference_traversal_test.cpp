// Listing 1 as the backends run it (bvh_traverse_observed in traversal/core/bvh_traverse.h: the
// tuned instruction, the box nodes' fast path) against its reference form
// (bvh_traverse_reference in bvh_traverse_reference.h: the instruction's reference form, every
// child pushed), bit for bit on hits, counters, streams and events, on both node formats, for
// camera, AO, random and LOD rays, with stack limits that make the fast path step aside and
// the stack overflow (docs/traversal.md §1).
#include <gtest/gtest.h>

#include <cstring>

#include "traversal_fixture.h"

namespace bvhsim::traversal::test {
namespace {

struct Traced {
    std::vector<uint32_t> stream, box_results, accepted;
    BvhTraversalHit hit{};
    BvhRayCounters counters{};
};

Traced traced(const BuiltScene& built, const BvhTraversalRay& ray, uint32_t stack_limit,
              bool reference) {
    Traced out;
    out.stream.resize(1u << 14);
    out.box_results.resize(4u << 12);
    out.accepted.resize(1u << 10);
    const BvhNodeMemory memory{built.image.words.data(), built.image.words.size(), nullptr, 0};
    const BvhDescriptor desc = descriptor_for(built.view(), TraversalOptions{});
    BvhTraversalEvents events{
        out.box_results.data(), 1u << 12, out.accepted.data(), 1u << 10, nullptr, 0u};
    const auto stream_room = static_cast<uint32_t>(out.stream.size());
    if (reference)
        bvh_traverse_reference(&memory, &desc, BVH_NODE_BOX32, &ray, 0u, stack_limit,
                               out.stream.data(), stream_room, &events, &out.hit, &out.counters);
    else
        bvh_traverse_observed(&memory, &desc, BVH_NODE_BOX32, &ray, 0u, stack_limit,
                              out.stream.data(), stream_room, &events, &out.hit, &out.counters);
    return out;
}

bool same_bits(const Traced& a, const Traced& b) {
    return std::memcmp(&a.hit, &b.hit, sizeof a.hit) == 0 &&
           std::memcmp(&a.counters, &b.counters, sizeof a.counters) == 0 && a.stream == b.stream &&
           a.box_results == b.box_results && a.accepted == b.accepted;
}

std::vector<BvhTraversalRay> with_lod(std::vector<BvhTraversalRay> rays, float tan, float width) {
    for (auto& ray : rays) {
        ray.lod_tan = tan;
        ray.lod_width = width;
        ray.flags |= BVH_RAY_LOD;
    }
    return rays;
}

class ReferenceTraversal : public ::testing::TestWithParam<std::string> {};

TEST_P(ReferenceTraversal, TheBackendsLoopGivesTheReferenceBits) {
    for (const bvh::NodeFormat& format : {bvh::radv_format(), bvh::amdvlk_format()}) {
        const BuiltScene& built = built_scene(GetParam(), format);
        const std::vector<std::pair<std::string, std::vector<BvhTraversalRay>>> batches = {
            {"camera", camera_batch(built, 24, 16)},
            {"ao 0", ao_batch(built, 0.0f, 0.2f, 24, 16)},
            {"ao 30", ao_batch(built, 30.0f, 0.2f, 24, 16)},
            {"random lod", random_batch(built, 400, 7, 0.176f)},
            {"camera lod width", with_lod(camera_batch(built, 24, 16), 0.05f, 0.01f * built.size)},
        };
        uint64_t overflows = 0, proxies = 0;
        for (const auto& [label, rays] : batches) {
            for (uint32_t stack_limit : {BVH_TRAVERSAL_STACK_CAPACITY, 5u, 2u}) {
                for (size_t i = 0; i < rays.size(); ++i) {
                    const Traced tuned = traced(built, rays[i], stack_limit, false);
                    const Traced reference = traced(built, rays[i], stack_limit, true);
                    ASSERT_TRUE(same_bits(tuned, reference))
                        << GetParam() << " (" << bvh::format_name(format) << "): " << label
                        << ", ray " << i << ", stack limit " << stack_limit;
                    overflows += reference.counters.stack_overflows;
                    proxies += reference.counters.proxies;
                }
            }
        }
        // The cases reach the paths the fast path leaves to the reference loop.
        if (GetParam() != "single_triangle") {
            EXPECT_GT(overflows, 0u) << GetParam();
            EXPECT_GT(proxies, 0u) << GetParam();
        }
    }
}

INSTANTIATE_TEST_SUITE_P(TestScenes, ReferenceTraversal,
                         ::testing::Values("cornell", "torus", "leaves", "single_triangle",
                                           "loft"));

}  // namespace
}  // namespace bvhsim::traversal::test
