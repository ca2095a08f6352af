#include "bvhsim/render/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace bvhsim::render {

float luminance(glm::vec3 c) {
    return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
}

double mean_luminance(const Image& image) {
    if (image.size() == 0) return 0.0;
    double sum = 0.0;
    for (const glm::vec3& p : image.pixels)
        sum += 0.2126 * static_cast<double>(p.r) + 0.7152 * static_cast<double>(p.g) +
               0.0722 * static_cast<double>(p.b);
    return sum / static_cast<double>(image.size());
}

double mean_bias(const Image& reference, const Image& test) {
    if (reference.width != test.width || reference.height != test.height)
        throw std::invalid_argument("mean_bias: the images differ in size");
    const double ref = mean_luminance(reference), mean = mean_luminance(test);
    if (ref == 0.0) return mean == 0.0 ? 0.0 : INFINITY;
    return mean / ref - 1.0;
}

ErrorMetrics compare_images(const Image& reference, const Image& test, double relmse_eps) {
    if (reference.width != test.width || reference.height != test.height)
        throw std::invalid_argument("compare_images: the images differ in size");
    ErrorMetrics metrics;
    metrics.relmse_eps = relmse_eps;
    if (reference.size() == 0) return metrics;
    double squared = 0.0, relative = 0.0;
    for (std::size_t i = 0; i < reference.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            const double r = reference.pixels[i][c], t = test.pixels[i][c];
            const double d2 = (t - r) * (t - r);
            squared += d2;
            relative += d2 / (r * r + relmse_eps);
        }
    }
    const double count = 3.0 * static_cast<double>(reference.size());
    metrics.rmse = std::sqrt(squared / count);
    metrics.relmse = relative / count;
    return metrics;
}

Image difference_image(const Image& reference, const Image& test, float gain) {
    if (reference.width != test.width || reference.height != test.height)
        throw std::invalid_argument("difference_image: the images differ in size");
    Image out(reference.width, reference.height);
    for (std::size_t i = 0; i < out.size(); ++i) {
        const float d = linear_to_srgb(luminance(test.pixels[i])) -
                        linear_to_srgb(luminance(reference.pixels[i]));
        const float v = std::min(1.0f, std::fabs(d) * gain);
        out.pixels[i] = d > 0.0f ? glm::vec3(v, 0.15f * v, 0.0f) : glm::vec3(0.0f, 0.35f * v, v);
    }
    return out;
}

void require_lit(const Image& image, const std::string& which) {
    const double mean = mean_luminance(image);
    if (mean > kBlackMeanLuminance) return;
    char value[32];
    std::snprintf(value, sizeof value, "%.3g", mean);
    throw BlackImageError("the scene has no light that reaches the camera (the " + which +
                          " image is black, mean luminance " + value +
                          "); no errors reported against it (--environment lights it)");
}

}  // namespace bvhsim::render
