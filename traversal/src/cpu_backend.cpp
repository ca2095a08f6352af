// The cpu backend: Listing 1 in C++ (the shared core), over all cores, deterministically.
#include <algorithm>
#include <stdexcept>
#include <vector>

#include "bvhsim/host/host_properties.h"
#include "bvhsim/traversal/parallel_for.h"
#include "bvhsim/traversal/traversal_backend.h"

namespace bvhsim::traversal {
namespace {

// One ray's Listing 1 (recording its stream when given room), with the instruction inlined
// (flatten) and compiled three times on x86-64 (bvh_x86_clones.h): for AVX-512, for AVX2 and for
// the portable baseline, the one the CPU has chosen at load time. The clones perform the same
// IEEE operations, so the bits do not depend on the CPU.
#if defined(__x86_64__) && defined(__clang__)
__attribute__((BVH_X86_CLONES))  // Clang takes no flatten with target_clones
#elif defined(__x86_64__) && defined(__GNUC__)
__attribute__((BVH_X86_CLONES, flatten))
#endif
void traverse_ray(const BvhNodeMemory* memory, const BvhDescriptor* desc, uint32_t root,
                  const BvhTraversalRay* ray, uint32_t flags, uint32_t stack_limit,
                  uint32_t* stream, uint32_t stream_room, BvhTraversalHit* hit,
                  BvhRayCounters* counters) {
    bvh_traverse(memory, desc, root, ray, flags, stack_limit, stream, stream_room, hit, counters);
}

// The rays [0, count), BVH_RAYS_IN_FLIGHT at a time (bvh_traverse_in_flight) or one at a time;
// compiled as traverse_ray is.
#if defined(__x86_64__) && defined(__clang__)
__attribute__((BVH_X86_CLONES))
#elif defined(__x86_64__) && defined(__GNUC__)
__attribute__((BVH_X86_CLONES, flatten))
#endif
void traverse_rays(const BvhNodeMemory* memory, const BvhDescriptor* desc, uint32_t root,
                   const BvhTraversalRay* rays, size_t count, uint32_t flags,
                   uint32_t stack_limit, bool in_flight, BvhTraversalHit* hits,
                   BvhRayCounters* counters) {
    if (in_flight) {
        bvh_traverse_in_flight(memory, desc, root, rays, count, flags, stack_limit, hits, counters);
        return;
    }
    for (size_t i = 0; i < count; ++i) {
        // Local records, stored once: the loop updates its counters every iteration.
        BvhTraversalHit hit;
        BvhRayCounters ray_counters;
        bvh_traverse(memory, desc, root, &rays[i], flags, stack_limit, nullptr, 0, &hit,
                     &ray_counters);
        hits[i] = hit;
        counters[i] = ray_counters;
    }
}

// The host's last-level cache in bytes, as the kernel reports it (host_properties.h; 32 MiB when
// it does not). Interleaving pays when the node image misses it, and costs when the image is
// cached (docs/traversal.md §1, "Rays in flight").
size_t last_level_cache_bytes() {
    const size_t bytes = host::host_properties().last_level_cache_bytes();
    return bytes ? bytes : size_t{32} << 20;
}

class CpuBackend final : public TraversalBackend {
  public:
    explicit CpuBackend(unsigned threads) : m_threads(threads) {}
    std::string name() const override { return "cpu"; }

    void trace(const NodeImageView& image, std::span<const BvhTraversalRay> rays,
               const TraversalOptions& options, TraversalResult& result) override {
        result.reset(rays.size());
        if (!options.record_streams) {
            run_pass(image, rays, options, result);
            return;
        }
        run_recording_pass(image, rays, options, result);
    }

  private:
    void run_pass(const NodeImageView& image, std::span<const BvhTraversalRay> rays,
                  const TraversalOptions& options, TraversalResult& result) const {
        const BvhNodeMemory memory{image.words.data(), image.words.size(), image.coverage.data(),
                                   image.coverage.size()};
        const BvhDescriptor desc = descriptor_for(image, options);
        const uint32_t flags = options.model.core_flags();
        constexpr size_t kChunk = 256;
        const size_t chunks = (rays.size() + kChunk - 1) / kChunk;
        const bool in_flight = rays_in_flight(
            options.interleaving, image.words.size() * sizeof(uint32_t), last_level_cache_bytes());
        parallel_for(chunks, m_threads, 1, [&](size_t c) {
            const size_t first = c * kChunk;
            traverse_rays(&memory, &desc, image.root, rays.data() + first,
                          std::min(kChunk, rays.size() - first), flags, options.stack_limit,
                          in_flight, result.hits.data() + first, result.counters.data() + first);
        });
    }

    // One traversal per ray that also records its stream: each chunk of rays appends to its
    // own buffer (a ray whose stream outgrows the room left is traversed again with enough),
    // and the buffers are joined in ray order, so the result does not depend on the threads.
    void run_recording_pass(const NodeImageView& image, std::span<const BvhTraversalRay> rays,
                            const TraversalOptions& options, TraversalResult& result) const {
        constexpr size_t kChunk = 256;
        constexpr size_t kRoom = 4096;  // free entries kept ahead of each ray
        const BvhNodeMemory memory{image.words.data(), image.words.size(), image.coverage.data(),
                                   image.coverage.size()};
        const BvhDescriptor desc = descriptor_for(image, options);
        const uint32_t flags = options.model.core_flags();
        std::vector<std::vector<uint32_t>> chunks((rays.size() + kChunk - 1) / kChunk);
        parallel_for(chunks.size(), m_threads, 1, [&](size_t c) {
            std::vector<uint32_t>& buffer = chunks[c];
            size_t used = 0;
            for (size_t i = c * kChunk; i < std::min(rays.size(), (c + 1) * kChunk); ++i) {
                BvhTraversalHit hit;
                BvhRayCounters counters;
                for (size_t room = kRoom;; room = counters.iterations) {
                    if (buffer.size() < used + room) buffer.resize(used + room);
                    traverse_ray(&memory, &desc, image.root, &rays[i], flags, options.stack_limit,
                                 buffer.data() + used, static_cast<uint32_t>(room), &hit,
                                 &counters);
                    if (counters.iterations <= room) break;
                }
                used += counters.iterations;
                result.hits[i] = hit;
                result.counters[i] = counters;
            }
            buffer.resize(used);
        });
        result.stream_offsets = stream_offsets_from(result.counters);
        result.stream_pointers.reserve(result.stream_offsets.back());
        for (auto& buffer : chunks) {
            result.stream_pointers.insert(result.stream_pointers.end(), buffer.begin(),
                                          buffer.end());
            std::vector<uint32_t>().swap(buffer);
        }
    }

    unsigned m_threads;
};

}  // namespace

std::unique_ptr<TraversalBackend> make_cpu_backend(unsigned threads) {
    return std::make_unique<CpuBackend>(threads);
}

}  // namespace bvhsim::traversal
