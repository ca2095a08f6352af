#include "tile_timing.h"

#include <string>
#include <utility>
#include <vector>

#include "bvhsim/render/render_report.h"

namespace bvhsim::render {
namespace {

RenderResult render_frame(const RenderContext& context, const RenderSettings& settings,
                          const ProgressFn& progress, const traversal::DensityPlan* tiles) {
    return settings.mode == RenderMode::kAo ? render_ao_frame(context, settings, progress, tiles)
                                            : render_pt_frame(context, settings, progress, tiles);
}

// gpu.scale "auto" of a tile frame: its bands' share of their frame.
timing::TimingConfig tile_config(timing::TimingConfig config, const traversal::DensityPlan& plan) {
    if (config.gpu_scale == timing::kGpuScaleAuto) config.gpu_scale = plan.gpu_scale();
    return config;
}

// The cache key of a tile frame: every setting but the seed.
std::string tile_key(const RenderSettings& settings) {
    RenderSettings unseeded = settings;
    unseeded.seed = 0;
    return settings_json(unseeded).dump();
}

// The tile frame's timing, traced once per key (renders differing in their seed share it).
TileTiming tile_timing(const RenderContext& context, const RenderSettings& settings,
                       const traversal::DensityPlan& plan) {
    const bool band = context.sensitivity != nullptr;
    TileTimingCache* cache = context.tile_cache.get();
    const std::string key = tile_key(settings);
    if (cache) {
        const auto it = cache->find(key);
        if (it != cache->end() && (it->second.with_sensitivity || !band)) return it->second;
    }
    const timing::TimingConfig config = tile_config(*context.timing, plan);
    std::vector<timing::SensitivityVariant> variants;
    if (band)
        for (timing::SensitivityVariant variant : *context.sensitivity) {
            variant.config = tile_config(variant.config, plan);
            variants.push_back(std::move(variant));
        }
    RenderContext tiles = context;
    tiles.timing = &config;
    tiles.sensitivity = band ? &variants : nullptr;
    tiles.on_batch = nullptr;
    // One ray per pixel per pass: the run's samples are the tiles' pixels (density_tiles.h).
    RenderSettings one_sample = settings;
    one_sample.spp = 1;
    one_sample.ao_rays = 1;
    RenderResult result = render_frame(tiles, one_sample, {}, &plan);
    TileTiming timed{result.cost, result.timing, result.sensitivity_cycles, band,
                     traversal::density_json(plan, traversal::TimingDensity::kFrame)};
    if (cache) (*cache)[key] = timed;
    return timed;
}

}  // namespace

RenderResult render_timed_at_density(const RenderContext& context, const RenderSettings& settings,
                                     const ProgressFn& progress) {
    const int samples = settings.spp * (settings.mode == RenderMode::kAo ? settings.ao_rays : 1);
    const traversal::DensityPlan plan =
        traversal::density_plan(settings.width, settings.height, samples, traversal::kDensityBands,
                                traversal::kDensityWarmRows, context.density_frame_pixels);
    const bool own_frame = plan.bands.size() == 1 && plan.bands.front().warm_count == 0;
    if (!context.timing || context.density == traversal::TimingDensity::kRun || own_frame) {
        RenderResult result = render_frame(context, settings, progress, nullptr);
        if (context.timing)
            result.density = traversal::density_json(
                own_frame ? plan : traversal::own_plan(settings.width, settings.height),
                context.density);
        return result;
    }
    RenderContext untimed = context;
    untimed.timing = nullptr;
    untimed.sensitivity = nullptr;
    RenderResult result = render_frame(untimed, settings, progress, nullptr);
    const TileTiming tiles = tile_timing(context, settings, plan);
    // The tile frame's modeled cost per ray type and bounce; the rays and fetches stay the
    // render's own.
    for (const auto& [key, cost] : tiles.cost.entries()) {
        RayCost& own = result.cost.at(key.first, key.second);
        own.cycles = cost.cycles;
        own.wave_cycles = cost.wave_cycles;
        own.lane_instructions = cost.lane_instructions;
        own.timed = cost.timed;
    }
    result.timing = tiles.timing;
    result.sensitivity_cycles = tiles.sensitivity_cycles;
    result.density = tiles.density;
    return result;
}

}  // namespace bvhsim::render
