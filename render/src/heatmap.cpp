#include "bvhsim/render/heatmap.h"

#include <algorithm>
#include <cmath>

namespace bvhsim::render {

double heatmap_scale(const std::vector<uint64_t>& counts) {
    if (counts.empty()) return 1.0;
    std::vector<uint64_t> sorted = counts;
    const size_t rank = std::min(sorted.size() - 1, (sorted.size() * 99) / 100);
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<ptrdiff_t>(rank), sorted.end());
    return std::max<double>(1.0, static_cast<double>(sorted[rank]));
}

glm::vec3 inferno(float t) {
    // Nine samples of matplotlib's inferno at t = 0, 1/8, ..., 1, linearly interpolated.
    static const glm::vec3 stops[9] = {
        {0.001f, 0.000f, 0.014f}, {0.122f, 0.047f, 0.282f}, {0.333f, 0.060f, 0.430f},
        {0.533f, 0.134f, 0.416f}, {0.735f, 0.216f, 0.330f}, {0.902f, 0.364f, 0.184f},
        {0.986f, 0.573f, 0.028f}, {0.973f, 0.812f, 0.216f}, {0.988f, 0.998f, 0.645f}};
    const float x = std::clamp(std::isfinite(t) ? t : 0.0f, 0.0f, 1.0f) * 8.0f;
    const int i = std::min(7, static_cast<int>(x));
    return glm::mix(stops[i], stops[i + 1], x - static_cast<float>(i));
}

Image heatmap_image(const std::vector<uint64_t>& counts, int width, int height, double scale) {
    Image image(width, height);
    for (size_t i = 0; i < image.size() && i < counts.size(); ++i)
        image.pixels[i] = inferno(static_cast<float>(static_cast<double>(counts[i]) / scale));
    return image;
}

}  // namespace bvhsim::render
