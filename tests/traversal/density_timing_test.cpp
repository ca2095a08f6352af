// The density rule (traversal/density_tiles.h, isa_model/timing/README.md "Ray density"): a
// small run timed on bands of its 1080p-density frame, their warm-up rows warming the caches,
// gives the relative cycles of the whole frame where the scene outgrows the caches; the rays
// it times are the frame's own.
#include <gtest/gtest.h>

#include <cmath>

#include "bvhsim/traversal/density_tiles.h"
#include "bvhsim/traversal/workload_timing.h"

namespace bvhsim::traversal {
namespace {

TEST(DensityPlan, BandsOfTheFrameEndWithTheirStrataAndNeverOverlap) {
    const DensityPlan plan = density_plan(320, 180, 4);
    EXPECT_EQ(plan.frame_width, 1920);
    EXPECT_EQ(plan.frame_height, 1080);
    ASSERT_EQ(plan.bands.size(), static_cast<size_t>(kDensityBands));
    EXPECT_EQ(plan.timed_pixels(), 320u * 180u * 4u);
    EXPECT_DOUBLE_EQ(plan.gpu_scale(), 1.0 / 9.0);
    size_t end = 0, local = 0;
    for (size_t k = 0; k < plan.bands.size(); ++k) {
        const DensityBand& band = plan.bands[k];
        EXPECT_GE(band.first - band.warm_count, end);  // warm-up never reaches the band before
        EXPECT_LE(band.warm_count, static_cast<size_t>(kDensityWarmRows) * 1920u);
        EXPECT_EQ(band.first % 1920, 0u);
        EXPECT_EQ((band.first + band.count) % 1920, 0u);
        EXPECT_EQ((band.first + band.count) / 1920, (k + 1) * 1080 / plan.bands.size());
        EXPECT_TRUE(plan.warm_pixel(local + band.warm_count - 1));
        EXPECT_FALSE(plan.warm_pixel(local + band.warm_count));
        EXPECT_EQ(plan.frame_pixel(local + band.warm_count), band.first);
        local += band.warm_count + band.count;
        end = band.first + band.count;
    }
    EXPECT_EQ(end, plan.frame_pixels());  // the last band ends with the frame
    EXPECT_EQ(local, plan.local_pixels());
    // A run of at least 1080p is its own frame.
    const DensityPlan own = density_plan(1920, 1080, 4);
    ASSERT_EQ(own.bands.size(), 1u);
    EXPECT_EQ(own.bands[0].warm_count, 0u);
    EXPECT_EQ(own.timed_pixels(), 1920u * 1080u);
}

// The warm-up before a band is at most kDensityWarmRatio times its pixels and kDensityWarmRows
// rows: a tiny run's tile frame costs a few times its own rays, not 128 rows a band.
TEST(DensityPlan, TheWarmUpIsBoundByTheBandAndByItsRows) {
    const DensityPlan tiny = density_plan(32, 18, 1);  // 96 pixels a band
    ASSERT_EQ(tiny.bands.size(), static_cast<size_t>(kDensityBands));
    for (const DensityBand& band : tiny.bands)
        EXPECT_EQ(band.warm_count, static_cast<size_t>(kDensityWarmRatio) * band.count);
    EXPECT_EQ(tiny.local_pixels(), (1u + kDensityWarmRatio) * tiny.timed_pixels());
    const DensityPlan large = density_plan(320, 180, 4);  // 20 rows a band
    for (const DensityBand& band : large.bands)
        EXPECT_EQ(band.warm_count, static_cast<size_t>(kDensityWarmRows) * 1920u);
    const DensityPlan unwarmed =
        density_plan(32, 18, 1, kDensityBands, kDensityWarmRows, 1920 * 1080, 0);
    EXPECT_EQ(unwarmed.local_pixels(), unwarmed.timed_pixels());
}

// A memory-bound machine for a small scene: no Infinity Cache, an L2 of a sixth of the torus's
// node image (about 1.5 MB), a narrow DRAM, 8 CUs as the "full" GPU.
timing::TimingConfig small_caches() {
    timing::TimingConfig config;
    config.compute_units = 8;
    config.cus_per_shader_array = 4;
    config.infinity_cache_enabled = false;
    config.l0 = {4 * 1024, 4, 68};
    config.l1 = {8 * 1024, 8, 120};
    config.l2 = {256 * 1024, 16, 215};
    config.dram_bandwidth_gb_per_s = 32.0;
    return config;
}

double relative(const WorkloadTiming& timed) {
    return static_cast<double>(timed.measured.total_cycles) /
           static_cast<double>(timed.baseline->total_cycles);
}

TEST(DensityRule, SmallRunMatchesTheFullFrameOnAMemoryBoundScene) {
    constexpr int kFrameWidth = 384, kFrameHeight = 216;  // the "1080p" frame of this test
    constexpr size_t kFramePixels = kFrameWidth * kFrameHeight;
    const bvh::PreparedScene prepared = bvh::prepare_scene("torus", {}, 16.0f / 9.0f);
    timing::TimingConfig config = small_caches();
    Workload full;
    full.scene = "torus";
    full.width = kFrameWidth;
    full.height = kFrameHeight;
    full.angle_degrees = 30.0f;
    full.threads = 2;
    config.gpu_scale = 1.0;
    const WorkloadTiming frame = time_workload(full, prepared, config, TimingDensity::kRun);
    ASSERT_TRUE(frame.baseline.has_value());
    EXPECT_STREQ(frame.baseline->regime().bound, "memory");

    Workload small = full;
    small.width = 96;
    small.height = 54;
    small.ao_rays = 4;
    config.gpu_scale = timing::kGpuScaleAuto;
    const int warm_rows = kDensityWarmRows * kFrameHeight / 1080;
    const DensityPlan plan = density_plan(96, 54, 4, 3, warm_rows, kFramePixels);
    ASSERT_EQ(plan.frame_width, kFrameWidth);
    const WorkloadTiming tiles = time_workload_on_plan(small, prepared, config, plan);
    EXPECT_EQ(tiles.measured.gpu.compute_units, 2u);  // a quarter of the frame on 8 CUs
    EXPECT_NEAR(relative(tiles), relative(frame), 0.05);
    // The rule before (the run's own rays on a quarter of the GPU) misses by more.
    const WorkloadTiming own = time_workload(small, prepared, config, TimingDensity::kRun);
    EXPECT_GT(std::fabs(relative(own) - relative(frame)), 0.05);
    // Without the warm-up the tiles' L2 misses the lines the rows above would have left.
    const DensityPlan cold = density_plan(96, 54, 4, 3, 0, kFramePixels);
    const WorkloadTiming unwarmed = time_workload_on_plan(small, prepared, config, cold);
    const double l2_frame = frame.baseline->cache[2].hit_rate();
    EXPECT_LT(std::fabs(tiles.baseline->cache[2].hit_rate() - l2_frame),
              std::fabs(unwarmed.baseline->cache[2].hit_rate() - l2_frame));
}

TEST(DensityRule, SameBitsOnAnyThreadCount) {
    const bvh::PreparedScene prepared = bvh::prepare_scene("torus", {}, 16.0f / 9.0f);
    Workload w;
    w.scene = "torus";
    w.width = 64;
    w.height = 36;
    w.ao_rays = 2;
    w.angle_degrees = 30.0f;
    const DensityPlan plan = density_plan(64, 36, 2, 3, 8, 256 * 144);
    std::string first;
    for (unsigned threads : {1u, 2u, 4u}) {
        w.threads = threads;
        const WorkloadTiming timed = time_workload_on_plan(w, prepared, small_caches(), plan);
        const std::string bits = timed.measured.to_json().dump() + timed.baseline->to_json().dump();
        if (first.empty()) first = bits;
        EXPECT_EQ(bits, first) << threads << " threads";
    }
}

}  // namespace
}  // namespace bvhsim::traversal
