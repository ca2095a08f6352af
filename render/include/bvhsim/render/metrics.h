// metrics.h: image-error metrics for the speed-against-error study (relMSE and RMSE; FLIP is
// flip_metric.h).
// Computed in double over every pixel and channel of linear images, in pixel order (one
// thread), so the same images always give the same bits.
#pragma once

#include "bvhsim/render/image.h"

namespace bvhsim::render {

/// relMSE's epsilon: eps = 0.01 as in SimpleImageIO's ComputeRelMSE (github.com/pgrit/
/// SimpleImageIO, the image library of many rendering-research codes).
inline constexpr double kRelMseEpsilon = 0.01;

struct ErrorMetrics {
    double rmse = 0.0;    ///< sqrt(mean over pixels and channels of (test - ref)^2)
    double relmse = 0.0;  ///< mean of (test - ref)^2 / (ref^2 + eps)
    double relmse_eps = kRelMseEpsilon;
};

/// RMSE and relMSE of `test` against `reference` (same size, else std::invalid_argument).
ErrorMetrics compare_images(const Image& reference, const Image& test,
                            double relmse_eps = kRelMseEpsilon);

/// Gain of the difference image: a display difference of 1 / gain saturates.
inline constexpr float kDifferenceGain = 4.0f;

/// A signed difference picture of what a person sees: d = sRGB(lum(test)) - sRGB(lum(ref)),
/// red where the test is brighter, blue where darker, black where equal; |d| >= 1 / gain
/// saturates. Display values (write_png without encoding).
Image difference_image(const Image& reference, const Image& test, float gain = kDifferenceGain);

/// Rec. 709 luminance of a linear colour.
float luminance(glm::vec3 c);

/// Mean Rec. 709 luminance over every pixel, in double, in pixel order.
double mean_luminance(const Image& image);

/// Signed bias of the mean: mean_luminance(test) / mean_luminance(reference) - 1 (0 when
/// both are black; +inf when only the reference is). Size mismatch: std::invalid_argument.
double mean_bias(const Image& reference, const Image& test);

}  // namespace bvhsim::render
