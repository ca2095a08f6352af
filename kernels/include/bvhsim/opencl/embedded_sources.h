// The OpenCL kernels and the shared core headers, embedded at build time
// (cmake/embed_sources.cmake), looked up by file name.
#pragma once

#include <string_view>
#include <vector>

namespace bvhsim::opencl {

struct EmbeddedSource {
    std::string_view name;  // file name, e.g. "bvh_intersect.h" or "isa_eval.cl"
    std::string_view text;
};

const std::vector<EmbeddedSource>& embedded_sources();

}  // namespace bvhsim::opencl
