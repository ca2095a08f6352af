// One traversal interface over two backends (docs/traversal.md §1): a batch of rays in, the
// nearest hits and per-ray counters out, and optionally each ray's instruction stream (the
// node pointers in issue order) for the timing model and for traces. Both backends run
// Listing 1 from traversal/core/bvh_traverse.h, so they agree bit for bit.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bvh_traverse.h"
#include "bvhsim/isa/instruction.h"

namespace bvhsim::traversal {

/// The node memory image the instruction reads (word 0 = byte 0 = the T# base).
struct NodeImageView {
    std::span<const uint32_t> words;
    uint32_t root = BVH_NODE_BOX32;  ///< a box32 root at byte 0
    /// The coverage table beside the nodes (isa_model/core/bvh_layout.h; empty: none, every
    /// coverage full), which the coverage LOD policy reads.
    std::span<const uint32_t> coverage = {};
};

/// How a CPU schedules each thread's rays (the cpu backend, the opencl backend on a CPU
/// device); hits and counters do not depend on it
/// (docs/traversal.md §1).
enum class RayInterleaving {
    kAuto,          ///< rays in flight when the node image far exceeds the cache (the host's last
                    ///< level; an OpenCL CPU device's global memory cache): rays_in_flight()
    kOneRay,        ///< one ray at a time, from the root to its end
    kRaysInFlight,  ///< BVH_RAYS_IN_FLIGHT rays stepped in turn, each one's next node prefetched
};

/// kAuto's rule: rays in flight when the node image is more than this many times the cache.
/// A ray batch touches a small part of the image (its upper levels and the nodes near its
/// rays), so an image a few times the cache still mostly hits: measured on a 32 MiB L3, the
/// loft (0.11 GB) was 35 % slower with rays in flight, the courtyard (0.30 GB) unchanged
/// and the city (1.28 GB) faster (docs/traversal.md §1, "Rays in flight").
inline constexpr size_t kInFlightImageOverCache = 16;

/// Whether a pass steps rays in flight: as `interleaving` says, or with kAuto when the node
/// image (`image_bytes`) exceeds kInFlightImageOverCache times the cache that would hold it
/// (`cache_bytes`).
inline bool rays_in_flight(RayInterleaving interleaving, size_t image_bytes, size_t cache_bytes) {
    if (interleaving != RayInterleaving::kAuto)
        return interleaving == RayInterleaving::kRaysInFlight;
    return image_bytes / kInFlightImageOverCache > cache_bytes;
}

struct TraversalOptions {
    /// Stack entries a ray may use (at most BVH_TRAVERSAL_STACK_CAPACITY = 64).
    uint32_t stack_limit = BVH_TRAVERSAL_STACK_CAPACITY;
    /// The T# the traversal issues the instruction with (AMD's RDNA2 defaults: grow 6, sort,
    /// barycentric return mode). The traversal needs return mode 1. Its size field is set
    /// from the image by descriptor_for().
    BvhDescriptor descriptor = bvh_descriptor_default(0);
    /// Model options (the watertight triangle test).
    isa::ModelOptions model;
    /// Record every ray's instruction stream (costs a second pass).
    bool record_streams = false;
    /// The schedule of a pass without streams: the cpu backend and the opencl backend on a CPU
    /// device (a GPU runs one ray per work item).
    RayInterleaving interleaving = RayInterleaving::kAuto;
};

/// Per-ray results of one batch, indexed like the rays.
struct TraversalResult {
    std::vector<BvhTraversalHit> hits;
    std::vector<BvhRayCounters> counters;
    /// With record_streams: ray i issued stream_pointers[stream_offsets[i] .. [i + 1]).
    std::vector<uint64_t> stream_offsets;
    std::vector<uint32_t> stream_pointers;
    /// Sized for `rays` hits and counters, no streams: how every backend's trace() starts.
    void reset(size_t rays) {
        hits.resize(rays);
        counters.resize(rays);
        stream_offsets.clear();
        stream_pointers.clear();
    }
};

class TraversalBackend {
  public:
    virtual ~TraversalBackend() = default;
    virtual std::string name() const = 0;
    /// Traces `rays` against `image`. Deterministic: the same inputs give the same bits.
    virtual void trace(const NodeImageView& image, std::span<const BvhTraversalRay> rays,
                       const TraversalOptions& options, TraversalResult& result) = 0;
};

/// "cpu" (threads = 0: all cores) or "opencl" (PoCL or the device that
/// BVHSIM_OPENCL_PLATFORM / BVHSIM_OPENCL_DEVICE select). Throws std::invalid_argument for
/// another name and std::runtime_error when OpenCL is unavailable.
std::unique_ptr<TraversalBackend> make_backend(std::string_view name, unsigned threads = 0);

/// Whether make_backend("opencl") can work here (an OpenCL platform with a device).
bool opencl_available(std::string* why_not = nullptr);

/// The names make_backend accepts in this build.
std::vector<std::string> backend_names();

/// The options' descriptor with T#.size covering the image (number of 64-byte nodes - 1).
BvhDescriptor descriptor_for(const NodeImageView& image, const TraversalOptions& options);

/// Prefix sums of the counters' iterations: the stream offsets of a second, recording pass.
std::vector<uint64_t> stream_offsets_from(std::span<const BvhRayCounters> counters);

/// Sums of the per-ray counters (64-bit, so a frame never wraps).
struct CounterTotals {
    uint64_t rays = 0, box_fetches = 0, tri_fetches = 0, proxies = 0, iterations = 0,
             stack_overflows = 0;
    uint32_t stack_peak = 0;
    void add(const BvhRayCounters& counters);
    void add(const CounterTotals& other);
};
CounterTotals total(std::span<const BvhRayCounters> counters);

}  // namespace bvhsim::traversal
