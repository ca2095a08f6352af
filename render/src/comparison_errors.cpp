#include "bvhsim/render/comparison_errors.h"

namespace bvhsim::render {
namespace {

std::optional<double> at(const std::vector<std::optional<double>>& values, size_t i) {
    return i < values.size() ? values[i] : std::nullopt;
}

}  // namespace

ComparisonErrors measure_errors(const RenderComparison& c, const std::vector<FlipResult>& flips) {
    ComparisonErrors errors;
    const FlipResult& flip = flips.front();
    errors.lod = {compare_images(c.exact->image, c.lod->image), at(flip.means, 0)};
    errors.noise_floor = {compare_images(c.exact->image, c.noise->image), at(flip.means, 1)};
    if (!flip.warning.empty()) errors.warnings.push_back(flip.warning);
    if (c.reference)
        errors.reference = reference_errors(*c.reference, flips.back(), errors.warnings);
    return errors;
}

}  // namespace bvhsim::render
