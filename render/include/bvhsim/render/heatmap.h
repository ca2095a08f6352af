// heatmap.h: node-visit pictures per pixel (the paper's Fig. 8): the box-node and
// triangle-node fetches of every ray a pixel spawned, summed, coloured on one fixed scale so
// the exact and LOD pictures of a render compare directly.
#pragma once

#include <cstdint>
#include <vector>

#include "bvhsim/render/image.h"

namespace bvhsim::render {

/// Fetch counts summed per pixel (integers: the sum is the same whatever the thread order).
struct PixelCounters {
    int width = 0, height = 0;
    std::vector<uint64_t> box_fetches, tri_fetches;

    PixelCounters() = default;
    PixelCounters(int w, int h)
        : width(w),
          height(h),
          box_fetches(static_cast<size_t>(w) * h, 0),
          tri_fetches(static_cast<size_t>(w) * h, 0) {}
};

/// The value at which a heatmap saturates: the 99th percentile of `counts` (at least 1), so a
/// few extreme pixels do not wash out the picture. Taken from the exact render and shared.
double heatmap_scale(const std::vector<uint64_t>& counts);

/// Colours counts / scale (clamped to [0, 1]) with a perceptually ordered map close to
/// matplotlib's "inferno" (van der Walt & Smith 2015). Display values.
Image heatmap_image(const std::vector<uint64_t>& counts, int width, int height, double scale);

/// The colour map itself at t in [0, 1] (for tests and a legend).
glm::vec3 inferno(float t);

}  // namespace bvhsim::render
