// The opencl backend: kernels/traverse.cl on PoCL or any OpenCL 1.2 device. The node image
// is uploaded once and kept while the same image is traced again.
#include <algorithm>
#include <cstring>

#include "bvhsim/opencl/opencl_runtime.h"
#include "bvhsim/traversal/traversal_backend.h"

namespace bvhsim::traversal {

// The coverage buffer of an image without a table: one word, every coverage full (never read:
// the kernel is told it has 0 words).
constexpr uint32_t kNoCoverage = 0x00ffffffu;
namespace {

using opencl::check;

class OpenClBackend final : public TraversalBackend {
  public:
    OpenClBackend()
        : m_runtime(opencl::Runtime::shared()),
          m_kernel(m_runtime.kernel("traverse.cl", "traverse")),
          m_cpu_units(m_runtime.is_cpu() ? m_runtime.compute_units() : 0),
          m_cache_bytes(m_runtime.global_cache_bytes()) {}
    std::string name() const override { return "opencl"; }

    void trace(const NodeImageView& image, std::span<const BvhTraversalRay> rays,
               const TraversalOptions& options, TraversalResult& result) override {
        result.reset(rays.size());
        if (rays.empty()) return;
        upload_image(image);
        upload_coverage(image);
        const BvhDescriptor desc = descriptor_for(image, options);
        isa::Words4 tsharp = isa::encode_descriptor(desc);
        auto tsharp_buffer = m_runtime.buffer(CL_MEM_READ_ONLY, sizeof tsharp, tsharp.data());
        // The rays and results stay in the caller's memory (host buffers): on PoCL's CPU
        // device the kernel reads and writes them in place, with no copy and no fresh pages.
        const size_t hit_bytes = rays.size() * sizeof(BvhTraversalHit);
        const size_t counter_bytes = rays.size() * sizeof(BvhRayCounters);
        auto ray_buffer = m_runtime.host_buffer(CL_MEM_READ_ONLY, rays.size_bytes(), rays.data());
        auto hit_buffer = m_runtime.host_buffer(CL_MEM_WRITE_ONLY, hit_bytes, result.hits.data());
        auto counter_buffer =
            m_runtime.host_buffer(CL_MEM_WRITE_ONLY, counter_bytes, result.counters.data());
        Pass pass{tsharp_buffer.get(),
                  ray_buffer.get(),
                  hit_buffer.get(),
                  counter_buffer.get(),
                  static_cast<cl_uint>(rays.size()),
                  image.root,
                  options};
        run_pass(pass, nullptr, nullptr);
        m_runtime.sync_to_host(hit_buffer.get(), hit_bytes);
        m_runtime.sync_to_host(counter_buffer.get(), counter_bytes);
        if (!options.record_streams) return;
        result.stream_offsets = stream_offsets_from(result.counters);
        result.stream_pointers.assign(result.stream_offsets.back(), 0u);
        const size_t stream_bytes = result.stream_pointers.size() * 4;
        auto offsets = m_runtime.host_buffer(CL_MEM_READ_ONLY, result.stream_offsets.size() * 8,
                                             result.stream_offsets.data());
        auto streams =
            m_runtime.host_buffer(CL_MEM_WRITE_ONLY, stream_bytes, result.stream_pointers.data());
        run_pass(pass, streams.get(), offsets.get());
        m_runtime.sync_to_host(streams.get(), stream_bytes);
    }

  private:
    struct Pass {
        cl_mem tsharp, rays, hits, counters;
        cl_uint ray_count, root;
        const TraversalOptions& options;
    };

    void upload_image(const NodeImageView& image) {
        if (m_image && image.words.data() == m_image_data && image.words.size() == m_image_words &&
            std::memcmp(m_image_head, image.words.data(),
                        std::min<size_t>(sizeof m_image_head, image.words.size_bytes())) == 0)
            return;
        m_image = m_runtime.buffer(CL_MEM_READ_ONLY, image.words.size_bytes(), image.words.data());
        m_image_data = image.words.data();
        m_image_words = image.words.size();
        std::memcpy(m_image_head, image.words.data(),
                    std::min<size_t>(sizeof m_image_head, image.words.size_bytes()));
        m_coverage.reset();
    }

    // The coverage table (a one-word buffer standing for none: the kernel reads no word of it).
    void upload_coverage(const NodeImageView& image) {
        if (m_coverage && image.coverage.data() == m_coverage_data &&
            image.coverage.size() == m_coverage_words)
            return;
        const bool none = image.coverage.empty();
        m_coverage = m_runtime.buffer(CL_MEM_READ_ONLY,
                                      none ? sizeof kNoCoverage : image.coverage.size_bytes(),
                                      none ? &kNoCoverage : image.coverage.data());
        m_coverage_data = image.coverage.data();
        m_coverage_words = image.coverage.size();
    }

    // A GPU runs one ray per work item. A CPU device runs work-groups of one item, each over a
    // run of rays (docs/traversal.md §1, "The opencl backend on a CPU device"): up to 64 rays, so
    // the cost of a work-group is paid once per 64 rays, but at least 16 items per compute unit, so
    // the threads stay balanced on small batches.
    cl_uint rays_per_item(cl_uint ray_count) const {
        if (m_cpu_units == 0) return 1u;
        const cl_uint balanced = ray_count / (16u * m_cpu_units);
        return std::clamp<cl_uint>(balanced, 1u, 64u);
    }

    // Rays in flight per work item, on a CPU device only: for a node image larger than its
    // cache (docs/traversal.md §1, "Rays in flight"), or as the options say.
    bool interleaved(const TraversalOptions& options) const {
        return m_cpu_units != 0 && rays_in_flight(options.interleaving,
                                                  m_image_words * sizeof(uint32_t), m_cache_bytes);
    }

    template <typename T>
    void arg(cl_uint index, const T& value) {
        check(clSetKernelArg(m_kernel.get(), index, sizeof(T), &value), "clSetKernelArg");
    }

    void run_pass(const Pass& pass, cl_mem streams, cl_mem offsets) {
        const cl_ulong node_words = m_image_words;
        const cl_uint options = pass.options.model.core_flags(),
                      stack_limit = pass.options.stack_limit;
        const cl_uint record = streams ? 1u : 0u;
        cl_mem image = m_image.get(), coverage = m_coverage.get();
        const cl_ulong coverage_words = m_coverage_words;
        cl_mem stream_arg = streams ? streams : pass.counters;  // unused without recording
        cl_mem offset_arg = offsets ? offsets : pass.counters;
        arg(0, image);
        arg(1, node_words);
        arg(2, coverage);
        arg(3, coverage_words);
        arg(4, pass.tsharp);
        arg(5, pass.root);
        arg(6, pass.rays);
        arg(7, pass.ray_count);
        arg(8, options);
        arg(9, stack_limit);
        arg(10, pass.hits);
        arg(11, pass.counters);
        arg(12, stream_arg);
        arg(13, offset_arg);
        arg(14, record);
        const cl_uint per_item = rays_per_item(pass.ray_count);
        arg(15, per_item);
        const cl_uint interleave = interleaved(pass.options) ? 1u : 0u;
        arg(16, interleave);
        const size_t items = (size_t{pass.ray_count} + per_item - 1) / per_item;
        m_runtime.run(m_kernel.get(), items, m_cpu_units ? 1 : 0);
    }

    opencl::Runtime& m_runtime;
    opencl::Kernel m_kernel;
    cl_uint m_cpu_units;     // the CPU device's compute units; 0: not a CPU
    cl_ulong m_cache_bytes;  // the device's global memory cache
    opencl::Memory m_image;
    const uint32_t* m_image_data = nullptr;
    size_t m_image_words = 0;
    uint32_t m_image_head[64] = {};
    opencl::Memory m_coverage;
    const uint32_t* m_coverage_data = nullptr;
    size_t m_coverage_words = 0;
};

}  // namespace

std::unique_ptr<TraversalBackend> make_opencl_backend() {
    return std::make_unique<OpenClBackend>();
}

}  // namespace bvhsim::traversal
