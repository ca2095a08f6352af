// The opencl backend: kernels/traverse.cl on PoCL or any OpenCL 1.2 device. The node image
// is uploaded once and kept while the same image is traced again.
#include <cstring>

#include "bvhsim/traversal/traversal_backend.h"
#include "bvhsim/opencl/opencl_runtime.h"

namespace bvhsim::traversal {
namespace {

using opencl::check;

class OpenClBackend final : public TraversalBackend {
  public:
    OpenClBackend()
        : runtime_(opencl::Runtime::shared()),
          kernel_(runtime_.kernel("traverse.cl", "traverse")) {}
    std::string name() const override { return "opencl"; }

    void trace(const NodeImageView& image, std::span<const BvhTraversalRay> rays,
               const TraversalOptions& options, TraversalResult& result) override {
        result.hits.resize(rays.size());
        result.counters.resize(rays.size());
        result.stream_offsets.clear();
        result.stream_pointers.clear();
        if (rays.empty()) return;
        upload_image(image);
        const BvhDescriptor desc = descriptor_for(image, options);
        isa::Words4 tsharp = isa::encode_descriptor(desc);
        auto tsharp_buffer = runtime_.buffer(CL_MEM_READ_ONLY, sizeof tsharp, tsharp.data());
        auto ray_buffer = runtime_.buffer(CL_MEM_READ_ONLY, rays.size_bytes(), rays.data());
        auto hit_buffer = runtime_.buffer(CL_MEM_WRITE_ONLY, rays.size() * sizeof(BvhTraversalHit));
        auto counter_buffer =
            runtime_.buffer(CL_MEM_WRITE_ONLY, rays.size() * sizeof(BvhRayCounters));
        Pass pass{tsharp_buffer.get(),
                  ray_buffer.get(),
                  hit_buffer.get(),
                  counter_buffer.get(),
                  static_cast<cl_uint>(rays.size()),
                  image.root,
                  options};
        run_pass(pass, nullptr, nullptr);
        runtime_.read(hit_buffer.get(), rays.size() * sizeof(BvhTraversalHit), result.hits.data());
        runtime_.read(counter_buffer.get(), rays.size() * sizeof(BvhRayCounters),
                      result.counters.data());
        if (!options.record_streams) return;
        result.stream_offsets = stream_offsets_from(result.counters);
        result.stream_pointers.assign(result.stream_offsets.back(), 0u);
        auto offsets = runtime_.buffer(CL_MEM_READ_ONLY, result.stream_offsets.size() * 8,
                                       result.stream_offsets.data());
        auto streams = runtime_.buffer(CL_MEM_WRITE_ONLY, result.stream_pointers.size() * 4);
        run_pass(pass, streams.get(), offsets.get());
        runtime_.read(streams.get(), result.stream_pointers.size() * 4,
                      result.stream_pointers.data());
    }

  private:
    struct Pass {
        cl_mem tsharp, rays, hits, counters;
        cl_uint ray_count, root;
        const TraversalOptions& options;
    };

    void upload_image(const NodeImageView& image) {
        if (image_ && image.words.data() == image_data_ && image.words.size() == image_words_ &&
            std::memcmp(image_head_, image.words.data(),
                        std::min<size_t>(sizeof image_head_, image.words.size_bytes())) == 0)
            return;
        image_ = runtime_.buffer(CL_MEM_READ_ONLY, image.words.size_bytes(), image.words.data());
        image_data_ = image.words.data();
        image_words_ = image.words.size();
        std::memcpy(image_head_, image.words.data(),
                    std::min<size_t>(sizeof image_head_, image.words.size_bytes()));
    }

    template <typename T>
    void arg(cl_uint index, const T& value) {
        check(clSetKernelArg(kernel_.get(), index, sizeof(T), &value), "clSetKernelArg");
    }

    void run_pass(const Pass& pass, cl_mem streams, cl_mem offsets) {
        const cl_ulong node_words = image_words_;
        const cl_uint options = pass.options.model.core_flags(),
                      stack_limit = pass.options.stack_limit;
        const cl_uint record = streams ? 1u : 0u;
        cl_mem image = image_.get();
        cl_mem stream_arg = streams ? streams : pass.counters;  // unused without recording
        cl_mem offset_arg = offsets ? offsets : pass.counters;
        arg(0, image);
        arg(1, node_words);
        arg(2, pass.tsharp);
        arg(3, pass.root);
        arg(4, pass.rays);
        arg(5, pass.ray_count);
        arg(6, options);
        arg(7, stack_limit);
        arg(8, pass.hits);
        arg(9, pass.counters);
        arg(10, stream_arg);
        arg(11, offset_arg);
        arg(12, record);
        runtime_.run(kernel_.get(), pass.ray_count);
    }

    opencl::Runtime& runtime_;
    opencl::Kernel kernel_;
    opencl::Memory image_;
    const uint32_t* image_data_ = nullptr;
    size_t image_words_ = 0;
    uint32_t image_head_[64] = {};
};

}  // namespace

std::unique_ptr<TraversalBackend> make_opencl_backend() {
    return std::make_unique<OpenClBackend>();
}

}  // namespace bvhsim::traversal
