#include "bvhsim/traversal/traversal_backend.h"

#include <stdexcept>

#ifdef BVHSIM_WITH_OPENCL
#include "bvhsim/opencl/opencl_runtime.h"
#endif

namespace bvhsim::traversal {

std::unique_ptr<TraversalBackend> make_cpu_backend(unsigned threads);
#ifdef BVHSIM_WITH_OPENCL
std::unique_ptr<TraversalBackend> make_opencl_backend();
#endif

std::unique_ptr<TraversalBackend> make_backend(std::string_view name, unsigned threads) {
    if (name == "cpu") return make_cpu_backend(threads);
#ifdef BVHSIM_WITH_OPENCL
    if (name == "opencl") return make_opencl_backend();
#endif
    throw std::invalid_argument("unknown backend '" + std::string(name) + "' (choose one of: cpu" +
#ifdef BVHSIM_WITH_OPENCL
                                ", opencl" +
#endif
                                std::string(")"));
}

bool opencl_available(std::string* why_not) {
#ifdef BVHSIM_WITH_OPENCL
    return opencl::Runtime::create(why_not).has_value();
#else
    if (why_not) *why_not = "built without OpenCL (BVHSIM_WITH_OPENCL=OFF)";
    return false;
#endif
}

std::vector<std::string> backend_names() {
#ifdef BVHSIM_WITH_OPENCL
    return {"cpu", "opencl"};
#else
    return {"cpu"};
#endif
}

BvhDescriptor descriptor_for(const NodeImageView& image, const TraversalOptions& options) {
    BvhDescriptor desc = options.descriptor;
    desc.size = image.words.size() >= 16 ? image.words.size() / 16 - 1 : 0;
    if (!desc.triangle_return_mode)
        throw std::invalid_argument("the traversal needs triangle_return_mode 1 (barycentrics)");
    return desc;
}

std::vector<uint64_t> stream_offsets_from(std::span<const BvhRayCounters> counters) {
    std::vector<uint64_t> offsets(counters.size() + 1, 0);
    for (size_t i = 0; i < counters.size(); ++i)
        offsets[i + 1] = offsets[i] + counters[i].iterations;
    return offsets;
}

void CounterTotals::add(const BvhRayCounters& c) {
    add(CounterTotals{1, c.box_fetches, c.tri_fetches, c.proxies, c.iterations, c.stack_overflows,
                      c.stack_peak});
}

void CounterTotals::add(const CounterTotals& o) {
    rays += o.rays;
    box_fetches += o.box_fetches;
    tri_fetches += o.tri_fetches;
    proxies += o.proxies;
    iterations += o.iterations;
    stack_overflows += o.stack_overflows;
    stack_peak = std::max(stack_peak, o.stack_peak);
}

CounterTotals total(std::span<const BvhRayCounters> counters) {
    CounterTotals sum;
    for (const auto& c : counters) sum.add(c);
    return sum;
}

}  // namespace bvhsim::traversal
