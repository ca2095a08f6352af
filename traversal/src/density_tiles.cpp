#include "bvhsim/traversal/density_tiles.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bvhsim::traversal {

DensityPlan own_plan(int width, int height);

const char* timing_density_name(TimingDensity density) {
    return density == TimingDensity::kFrame ? "frame" : "run";
}

TimingDensity parse_timing_density(const std::string& name) {
    if (name == "frame") return TimingDensity::kFrame;
    if (name == "run") return TimingDensity::kRun;
    throw std::invalid_argument("timing density must be frame or run, got '" + name + "'");
}

size_t DensityPlan::timed_pixels() const {
    size_t n = 0;
    for (const DensityBand& band : bands) n += band.count;
    return n;
}

size_t DensityPlan::local_pixels() const {
    size_t n = 0;
    for (const DensityBand& band : bands) n += band.warm_count + band.count;
    return n;
}

double DensityPlan::gpu_scale() const {
    return frame_pixels() == 0
               ? 1.0
               : static_cast<double>(timed_pixels()) / static_cast<double>(frame_pixels());
}

size_t DensityPlan::frame_pixel(size_t local) const {
    for (const DensityBand& band : bands) {
        if (local < band.warm_count + band.count) return band.first - band.warm_count + local;
        local -= band.warm_count + band.count;
    }
    throw std::out_of_range("density plan: local pixel out of range");
}

bool DensityPlan::warm_pixel(size_t local) const {
    for (const DensityBand& band : bands) {
        if (local < band.warm_count + band.count) return local < band.warm_count;
        local -= band.warm_count + band.count;
    }
    throw std::out_of_range("density plan: local pixel out of range");
}

DensityPlan density_plan(int width, int height, int samples, int bands, int warm_rows,
                         size_t frame_pixels, int warm_ratio) {
    if (width <= 0 || height <= 0 || samples <= 0 || bands <= 0 || warm_rows < 0 || warm_ratio < 0)
        throw std::invalid_argument("density plan: sizes must be positive");
    const auto run_pixels = static_cast<size_t>(width) * static_cast<size_t>(height);
    const auto reference_pixels = static_cast<double>(frame_pixels);
    if (static_cast<double>(run_pixels) >= reference_pixels) return own_plan(width, height);
    DensityPlan plan;
    const double factor = std::sqrt(reference_pixels / static_cast<double>(run_pixels));
    plan.frame_width = static_cast<int>(std::lround(width * factor));
    plan.frame_height = static_cast<int>(std::lround(height * factor));
    const size_t pixels = std::min(run_pixels * static_cast<size_t>(samples), plan.frame_pixels());
    const auto row = static_cast<size_t>(plan.frame_width);
    const auto rows = static_cast<double>(plan.frame_height);
    const auto n = static_cast<size_t>(bands);
    size_t previous_end = 0;
    for (size_t k = 0; k < n; ++k) {
        const size_t count = pixels * (k + 1) / n - pixels * k / n;
        if (count == 0) continue;
        // The band ends where stratum k of the frame's rows ends (on a row start), so that the
        // last band ends with the frame: a dispatch's last waves set its tail.
        const auto stratum_end = static_cast<size_t>(
            std::lround(static_cast<double>(k + 1) * rows / static_cast<double>(n)));
        const size_t end = stratum_end * row;
        // A band shorter than a row sits in the middle of the stratum's last row, not at its
        // right edge.
        const size_t start =
            count < row ? end - row + (row - count) / 2 : end - std::min(end, count);
        size_t first = std::max(start, previous_end);
        first = std::min(first, plan.frame_pixels() - count);
        const size_t warm = std::min(
            {first, static_cast<size_t>(warm_rows) * row, static_cast<size_t>(warm_ratio) * count});
        const size_t warm_first = std::max(previous_end, first - warm);
        plan.bands.push_back({first - warm_first, first, count});
        previous_end = first + count;
    }
    return plan;
}

DensityPlan own_plan(int width, int height) {
    DensityPlan own;
    own.frame_width = width;
    own.frame_height = height;
    own.bands.push_back({0, 0, static_cast<size_t>(width) * static_cast<size_t>(height)});
    return own;
}

nlohmann::ordered_json density_json(const DensityPlan& plan, TimingDensity density) {
    return {{"rule", timing_density_name(density)},
            {"frame_width", plan.frame_width},
            {"frame_height", plan.frame_height},
            {"bands", plan.bands.size()},
            {"timed_pixels", plan.timed_pixels()},
            {"warm_pixels", plan.local_pixels() - plan.timed_pixels()},
            {"frame_share", plan.gpu_scale()}};
}

}  // namespace bvhsim::traversal
