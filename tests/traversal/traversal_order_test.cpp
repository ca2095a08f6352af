// Listing 1's order rules on a hand-made BVH where each rule has one right answer: children
// are visited nearest first, an any-hit ray stops at its first hit, and a full stack drops its
// oldest (farthest) entry. Hits alone cannot show these rules (a reversed order or a missing
// early exit still finds the nearest hit), so the tests check the instruction stream and the
// counters. Listing 1: Ikeda, Kulkarni and Harada (2022); docs/traversal.md.
#include <gtest/gtest.h>

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bvhsim/traversal/traversal_backend.h"
#include "isa_model/isa_test_util.h"

namespace bvhsim::traversal {
namespace {

// Triangle nodes at bytes 128, 192, 256, 320 (after the 128-byte box32 root at byte 0), in
// the planes z = 1, 2, 3, 4. The ray from (-0.5, -0.5, 0) along +z passes through every
// child box, hits the triangles at z = 2, 3, 4, and misses the one at z = 1 (its triangle is
// the other half of the same square box).
constexpr std::array<float, 4> kPlaneZ = {1, 2, 3, 4};

uint32_t triangle_pointer(int index) {
    return bvh_make_node_pointer(128 + 64 * static_cast<uint64_t>(index), BVH_NODE_TRIANGLE_0);
}

// The children are stored out of distance order (z = 3, 1, 4, 2) so that only the
// instruction's sort puts them nearest first.
std::vector<uint32_t> four_planes_image() {
    constexpr std::array<int, 4> kSlotPlane = {2, 0, 3, 1};
    std::vector<isa::test::Box> boxes;
    std::array<uint32_t, 4> children{};
    for (int slot = 0; slot < 4; ++slot) {
        const float z = kPlaneZ[kSlotPlane[slot]];
        boxes.push_back({{-1, -1, z}, {1, 1, z}});
        children[slot] = triangle_pointer(kSlotPlane[slot]);
    }
    std::vector<uint32_t> words = isa::test::box32_node(boxes, children);
    for (int plane = 0; plane < 4; ++plane) {
        const float z = kPlaneZ[plane];
        std::vector<uint32_t> node =
            plane == 0 ? isa::test::triangle_node({1, 1, z}, {-1, 1, z}, {1, -1, z})
                       : isa::test::triangle_node({-1, -1, z}, {1, -1, z}, {-1, 1, z});
        node[BVH_TRIANGLE_PRIMITIVE_WORD] = 100u + static_cast<uint32_t>(plane);
        words.insert(words.end(), node.begin(), node.end());
    }
    return words;
}

BvhTraversalRay ray_along_z(uint32_t flags = 0u) {
    BvhTraversalRay ray{};
    ray.origin[0] = -0.5f;
    ray.origin[1] = -0.5f;
    ray.origin[2] = 0.0f;
    ray.dir[2] = 1.0f;
    ray.extent = INFINITY;
    ray.flags = flags;
    return ray;
}

struct OneRay {
    BvhTraversalHit hit;
    BvhRayCounters counters;
    std::vector<uint32_t> stream;
};

OneRay trace_one(const std::string& backend_name, const BvhTraversalRay& ray,
                 uint32_t stack_limit = BVH_TRAVERSAL_STACK_CAPACITY) {
    static const std::vector<uint32_t> words = four_planes_image();
    static std::map<std::string, std::unique_ptr<TraversalBackend>> backends;
    auto& backend = backends[backend_name];
    if (!backend) backend = make_backend(backend_name, 1);
    TraversalOptions options;
    options.stack_limit = stack_limit;
    options.record_streams = true;
    TraversalResult result;
    const std::array<BvhTraversalRay, 1> rays = {ray};
    backend->trace({words, BVH_NODE_BOX32}, rays, options, result);
    OneRay out{result.hits.at(0), result.counters.at(0), {}};
    out.stream.assign(result.stream_pointers.begin() + static_cast<long>(result.stream_offsets[0]),
                      result.stream_pointers.begin() + static_cast<long>(result.stream_offsets[1]));
    return out;
}

std::vector<uint32_t> stream_of(std::initializer_list<int> planes) {
    std::vector<uint32_t> stream = {BVH_NODE_BOX32};
    for (int plane : planes) stream.push_back(triangle_pointer(plane));
    return stream;
}

class TraversalOrder : public ::testing::TestWithParam<std::string> {
  protected:
    void SetUp() override {
        std::string why_not;
        if (GetParam() == "opencl" && !opencl_available(&why_not))
            GTEST_SKIP() << "no OpenCL platform: " << why_not;
    }
};

TEST_P(TraversalOrder, ClosestHitVisitsChildrenNearestFirst) {
    const OneRay r = trace_one(GetParam(), ray_along_z());
    EXPECT_EQ(r.stream, stream_of({0, 1, 2, 3})) << "pushed farthest first, popped nearest first";
    EXPECT_EQ(r.hit.kind, BVH_HIT_TRIANGLE);
    EXPECT_EQ(r.hit.t, 2.0f);
    EXPECT_EQ(r.hit.primitive, 101u);
    EXPECT_EQ(r.counters.stack_peak, 4u);
    EXPECT_EQ(r.counters.stack_overflows, 0u);
}

TEST_P(TraversalOrder, AnyHitStopsAtTheFirstHit) {
    const OneRay r = trace_one(GetParam(), ray_along_z(BVH_RAY_ANY_HIT));
    EXPECT_EQ(r.stream, stream_of({0, 1})) << "z = 1 misses, z = 2 hits and ends the ray";
    EXPECT_EQ(r.counters.iterations, 3u);
    EXPECT_EQ(r.counters.tri_fetches, 2u);
    EXPECT_EQ(r.hit.t, 2.0f);
    EXPECT_EQ(r.hit.primitive, 101u);
}

TEST_P(TraversalOrder, FullStackDropsTheOldestEntry) {
    // Limit 2. Pushes z = 4, 3; z = 2 drops z = 4; z = 1 drops z = 3. Left: z = 2 and z = 1.
    // z = 1 misses, z = 2 hits. Dropping the newest entry instead would leave z = 4 and
    // z = 3 (or z = 4 and z = 1), and the ray would report t = 3 (or 4).
    const OneRay r = trace_one(GetParam(), ray_along_z(), 2);
    EXPECT_EQ(r.hit.t, 2.0f);
    EXPECT_EQ(r.hit.primitive, 101u);
    EXPECT_EQ(r.counters.stack_overflows, 2u);
    EXPECT_EQ(r.counters.stack_peak, 2u);
    EXPECT_EQ(r.stream, stream_of({0, 1}));
}

TEST_P(TraversalOrder, OneEntryStackKeepsOnlyTheNearestChild) {
    // Limit 1: every push after the first drops the entry below it; only z = 1 is left, and
    // it misses, so the ray misses although three triangles lie on it (counted, not silent).
    const OneRay r = trace_one(GetParam(), ray_along_z(), 1);
    EXPECT_EQ(r.hit.kind, BVH_HIT_NONE);
    EXPECT_EQ(r.counters.stack_overflows, 3u);
    EXPECT_EQ(r.stream, stream_of({0}));
}

INSTANTIATE_TEST_SUITE_P(Backends, TraversalOrder, ::testing::Values("cpu", "opencl"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace bvhsim::traversal
