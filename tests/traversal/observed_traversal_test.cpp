// The loop's events (docs/traversal.md §1): observing a ray never changes its traversal, and the
// events account for every fetch and every proxy the counters report.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <set>

#include "traversal_fixture.h"

namespace bvhsim::traversal::test {
namespace {

struct Observed {
    std::vector<uint32_t> stream, box_results, accepted;
    BvhTraversalHit hit{};
    BvhRayCounters counters{};
};

Observed observe(const BuiltScene& built, const BvhTraversalRay& ray, uint32_t box_room,
                 uint32_t accepted_room) {
    Observed out;
    out.stream.resize(1u << 16);
    out.box_results.resize(4u * box_room);
    out.accepted.resize(accepted_room);
    const BvhNodeMemory memory{built.image.words.data(), built.image.words.size(), nullptr, 0};
    const BvhDescriptor desc = descriptor_for(built.view(), TraversalOptions{});
    BvhTraversalEvents events{out.box_results.data(), box_room, out.accepted.data(),
                              accepted_room,          nullptr,  0u};
    bvh_traverse_observed(&memory, &desc, BVH_NODE_BOX32, &ray, 0u, BVH_TRAVERSAL_STACK_CAPACITY,
                          out.stream.data(), static_cast<uint32_t>(out.stream.size()), &events,
                          &out.hit, &out.counters);
    out.stream.resize(out.counters.iterations);
    return out;
}

TEST(ObservedTraversal, EventsAccountForEveryFetchAndProxy) {
    const BuiltScene& built = built_scene("loft");
    const auto rays = ao_batch(built, 10.0f, 0.1f, 32, 24);
    const TraversalResult record = trace("cpu", built, rays, true);
    uint64_t proxies = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
        const Observed seen = observe(built, rays[i], 1u << 14, 1u << 12);
        // Observing changes nothing: the backend's stream, counters and hit, bit for bit.
        ASSERT_EQ(0, std::memcmp(&seen.counters, &record.counters[i], sizeof seen.counters));
        ASSERT_EQ(0, std::memcmp(&seen.hit, &record.hits[i], sizeof seen.hit));
        ASSERT_TRUE(std::equal(seen.stream.begin(), seen.stream.end(),
                               record.stream_pointers.begin() + record.stream_offsets[i],
                               record.stream_pointers.begin() + record.stream_offsets[i + 1]));
        // Every fetch after the root and every proxy is a child some earlier box node hit.
        std::set<uint32_t> hit_children;
        uint32_t box_index = 0;
        for (size_t k = 0; k < seen.stream.size(); ++k) {
            if (k > 0) {
                EXPECT_TRUE(hit_children.count(seen.stream[k])) << "ray " << i;
            }
            if (!bvh_is_box_type(bvh_node_type(seen.stream[k]))) continue;
            for (uint32_t s = 0; s < 4; ++s) {
                const uint32_t child = seen.box_results[4u * box_index + s];
                if (child != BVH_INVALID_NODE) hit_children.insert(child);
            }
            ++box_index;
        }
        EXPECT_EQ(box_index, seen.counters.box_fetches);
        for (uint32_t k = 0; k < seen.counters.proxies; ++k) {
            EXPECT_TRUE(hit_children.count(seen.accepted[k])) << "ray " << i;
            EXPECT_FALSE(std::count(seen.stream.begin(), seen.stream.end(), seen.accepted[k]))
                << "an accepted child is never fetched";
        }
        proxies += seen.counters.proxies;
    }
    EXPECT_GT(proxies, 0u) << "the batch must exercise the extension";
}

TEST(ObservedTraversal, FullEventBuffersNeverChangeTheTraversal) {
    const BuiltScene& built = built_scene("loft");
    const auto rays = ao_batch(built, 10.0f, 0.1f, 16, 12);
    for (const auto& ray : rays) {
        const Observed roomy = observe(built, ray, 1u << 14, 1u << 12);
        const Observed cramped = observe(built, ray, 1, 0);
        ASSERT_EQ(0, std::memcmp(&roomy.counters, &cramped.counters, sizeof roomy.counters));
        ASSERT_EQ(0, std::memcmp(&roomy.hit, &cramped.hit, sizeof roomy.hit));
        ASSERT_EQ(roomy.stream, cramped.stream);
        if (roomy.counters.box_fetches > 0) {
            EXPECT_TRUE(std::equal(cramped.box_results.begin(), cramped.box_results.end(),
                                   roomy.box_results.begin()))
                << "the first box node's results are recorded before the buffer is full";
        }
    }
}

}  // namespace
}  // namespace bvhsim::traversal::test
