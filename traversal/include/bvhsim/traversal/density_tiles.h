// density_tiles.h: the pixels a study-size run times under the density rule
// (isa_model/timing/README.md, "Ray density"): bands of whole rows cut from the frame of the
// run's aspect at 1920x1080 pixel density, stratified over its height, as many pixels as the
// run has, each band preceded by the rows just above it, which only warm the caches.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace bvhsim::traversal {

/// Which rays the timing model times: kFrame (the default, "frame"), the bands of the frame a
/// run stands for, at 1080p pixel density; kRun ("run"), the run's own rays (the rule before).
enum class TimingDensity { kFrame, kRun };
const char* timing_density_name(TimingDensity density);
/// "frame" or "run"; throws std::invalid_argument otherwise.
TimingDensity parse_timing_density(const std::string& name);

/// One band: `warm_count` pixels of warm-up rows, then `count` timed pixels, from `first` on
/// (warm = [first - warm_count, first)), pixel indices of the frame (row-major).
struct DensityBand {
    size_t warm_count = 0;
    size_t first = 0;
    size_t count = 0;
};

/// Bands of the frame, in frame order. Local pixel j of a run over the plan counts the bands'
/// pixels in order, each band's warm-up pixels before its timed ones.
struct DensityPlan {
    int frame_width = 0;
    int frame_height = 0;
    std::vector<DensityBand> bands;

    size_t timed_pixels() const;
    size_t local_pixels() const;  ///< timed and warm-up pixels
    size_t frame_pixels() const {
        return static_cast<size_t>(frame_width) * static_cast<size_t>(frame_height);
    }
    /// The timed pixels' share of the frame: the GPU fraction the bands are timed on.
    double gpu_scale() const;
    /// Local pixel j's frame pixel, and whether it only warms the caches.
    size_t frame_pixel(size_t local) const;
    bool warm_pixel(size_t local) const;
};

/// Bands cut by default: enough strata for the frame's top, middle and bottom.
inline constexpr int kDensityBands = 6;
/// Warm-up rows before each band at most, in rows of the 1080p-density frame: about the
/// reach of the 128 MiB Infinity Cache on a scene that outgrows it (the city: its exact AO
/// rays' hit rate is 0.40 after 16 rows, 0.53 after 48, 0.61 after 128; the full frame's is
/// 0.58; isa_model/timing/README.md, "Ray density").
inline constexpr int kDensityWarmRows = 128;
/// Warm-up pixels before each band at most, as a multiple of the band's timed pixels: the
/// warm-up's cost stays within this many times the timed rays' (a band depends on the rows
/// above it through its first rows only; a tall band warms its later rows itself).
inline constexpr int kDensityWarmRatio = 8;

/// The plan of a width x height run that traces `samples` rays per pixel in its largest pass
/// (spp, times the AO rays per hit in AO): the frame of its aspect with about 1920 x 1080
/// pixels (width and height times the same factor, rounded), at one ray per pixel per pass;
/// `bands` bands of whole rows holding width x height x samples pixels in all (at most the
/// frame), each the `bands`-th share, ending where its stratum of frame rows ends (the last
/// band ends with the frame, whose last waves set a dispatch's tail), each after the pixels
/// just above it as its warm-up: at most `warm_rows` rows and `warm_ratio` times its own
/// pixels, never reaching into the band before. A run of at least 1920 x 1080 pixels is its
/// own frame: one band, every pixel, no warm-up. `frame_pixels` replaces 1920 x 1080 (tests
/// time a smaller reference frame).
DensityPlan density_plan(int width, int height, int samples = 1, int bands = kDensityBands,
                         int warm_rows = kDensityWarmRows, size_t frame_pixels = 1920 * 1080,
                         int warm_ratio = kDensityWarmRatio);

/// The run's own pixels as a plan: one band, every pixel, no warm-up (TimingDensity::kRun).
DensityPlan own_plan(int width, int height);

/// The plan as the reports give it ("density" of `bvhsim timing`, "timing.density" of
/// stats.json): {rule, frame_width, frame_height, bands, timed_pixels, warm_pixels,
/// frame_share}.
nlohmann::ordered_json density_json(const DensityPlan& plan, TimingDensity density);

}  // namespace bvhsim::traversal
