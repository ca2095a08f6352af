// libFuzzer target: the `bvhsim isa` line parser and instruction evaluation. Besides "no crash,
// no sanitizer report", it checks the extension's invariants on every vector that parses:
// lod_tan = lod_width = 0 gives the baseline's result words and never accepts; the LOD variant
// never changes result words; a NaN cone never accepts; dist29 is conservative.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string_view>

#include "bvhsim/isa_vector_json.h"

namespace {

void require(bool condition) {
    if (!condition) std::abort();  // libFuzzer reports the input
}

void check_invariants(const bvhsim::cli::IsaVector& vector) {
    using namespace bvhsim;
    const auto base = isa::image_bvh_intersect_ray(vector.memory, vector.descriptor,
                                                   vector.operands, vector.options);
    const auto zero =
        isa::image_bvh_intersect_ray_lod(vector.memory, vector.descriptor, vector.operands,
                                         {0.0f, 0.0f, 0u, 0.0f, 0u}, vector.options);
    require(zero.result == base.result);
    for (uint32_t word : zero.approx) require(!bvh_approx_accepted(word));
    if (vector.lod) {
        const auto lod = isa::image_bvh_intersect_ray_lod(
            vector.memory, vector.descriptor, vector.operands, *vector.lod, vector.options);
        require(lod.result == base.result);
        const auto nan = isa::image_bvh_intersect_ray_lod(
            vector.memory, vector.descriptor, vector.operands,
            {bvh_as_f32(0x7fc00000u), vector.lod->width, 0u, 0.0f, 0u}, vector.options);
        for (uint32_t word : nan.approx) require(!bvh_approx_accepted(word));
    }
    // dist29 conservative on the ray's extent bits as a sample value.
    const float t = vector.operands.ray.extent;
    if (t >= 0.0f) require(bvh_dist29_decode(bvh_dist29_encode(t)) <= t);
}

}  // namespace

// libFuzzer's entry point keeps its own name.
extern "C" int LLVMFuzzerTestOneInput(  // NOLINT(readability-identifier-naming)
    const uint8_t* data, size_t size) {
    const std::string_view line(reinterpret_cast<const char*>(data), size);
    try {
        const bvhsim::cli::IsaVector vector = bvhsim::cli::parse_isa_vector(line);
        const auto result = bvhsim::cli::evaluate(vector);
        (void)bvhsim::cli::format_isa_result(vector, result, true);
        check_invariants(vector);
    } catch (const std::invalid_argument&) {
        // A malformed line: the documented outcome.
    }
    return 0;
}
