// The cpu backend: Listing 1 in C++ (the shared core), over all cores, deterministically.
#include <stdexcept>

#include "backends/parallel_for.h"
#include "backends/traversal_backend.h"

namespace bvhsim::traversal {
namespace {

class CpuBackend final : public TraversalBackend {
  public:
    explicit CpuBackend(unsigned threads) : threads_(threads) {}
    std::string name() const override { return "cpu"; }

    void trace(const NodeImageView& image, std::span<const BvhTraversalRay> rays,
               const TraversalOptions& options, TraversalResult& result) override {
        result.hits.resize(rays.size());
        result.counters.resize(rays.size());
        run_pass(image, rays, options, nullptr, result);
        result.stream_offsets.clear();
        result.stream_pointers.clear();
        if (!options.record_streams) return;
        result.stream_offsets = stream_offsets_from(result.counters);
        result.stream_pointers.assign(result.stream_offsets.back(), 0u);
        run_pass(image, rays, options, &result.stream_offsets, result);
    }

  private:
    void run_pass(const NodeImageView& image, std::span<const BvhTraversalRay> rays,
                  const TraversalOptions& options, const std::vector<uint64_t>* offsets,
                  TraversalResult& result) const {
        const BvhNodeMemory memory{image.words.data(), image.words.size()};
        const BvhDescriptor desc = descriptor_for(image, options);
        const uint32_t flags = options.model.core_flags();
        parallel_for(rays.size(), threads_, 256, [&](size_t i) {
            uint32_t* stream = nullptr;
            uint32_t capacity = 0;
            if (offsets) {
                stream = result.stream_pointers.data() + (*offsets)[i];
                capacity = static_cast<uint32_t>((*offsets)[i + 1] - (*offsets)[i]);
            }
            // Local records, stored once: the loop updates its counters every iteration, and
            // writing them in place would share cache lines between threads at chunk edges.
            BvhTraversalHit hit;
            BvhRayCounters counters;
            bvh_traverse(&memory, &desc, image.root, &rays[i], flags, options.stack_limit, stream,
                         capacity, &hit, &counters);
            result.hits[i] = hit;
            result.counters[i] = counters;
        });
    }

    unsigned threads_;
};

}  // namespace

std::unique_ptr<TraversalBackend> make_cpu_backend(unsigned threads) {
    return std::make_unique<CpuBackend>(threads);
}

}  // namespace bvhsim::traversal
