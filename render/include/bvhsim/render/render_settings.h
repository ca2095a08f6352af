// render_settings.h: what a render needs besides the scene (the `bvhsim render` options), and
// the scene-side context every renderer reads.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <span>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bvhsim/bvh/bvh_image.h"
#include "bvhsim/render/environment.h"
#include "bvhsim/render/ray_stats.h"
#include "bvhsim/scene/scene.h"
#include "bvhsim/timing/sensitivity.h"
#include "bvhsim/timing/timing_config.h"
#include "bvhsim/timing/timing_report.h"
#include "bvhsim/traversal/density_tiles.h"
#include "bvhsim/traversal/material_sampling.h"
#include "bvhsim/traversal/ray_cone.h"
#include "bvhsim/traversal/traversal_backend.h"

namespace bvhsim::render {

enum class RenderMode { kAo, kPt };

/// The cone of the path tracer's next-event shadow rays: exact (theta = 0, w = 0, every
/// vertex), or deeper: from the second path vertex on they inherit the cone of the path
/// segment that reached the vertex.
enum class ShadowCone { kExact, kDeeper };
const char* shadow_cone_name(ShadowCone cone);
/// "exact" or "deeper"; throws std::invalid_argument otherwise.
ShadowCone parse_shadow_cone(const std::string& name);
const char* mode_name(RenderMode mode);
/// "ao" or "pt"; throws std::invalid_argument otherwise.
RenderMode parse_mode(const std::string& name);

struct RenderSettings {
    RenderMode mode = RenderMode::kAo;
    int width = 320;
    int height = 180;
    int spp = 4;        ///< samples (camera rays) per pixel
    uint32_t seed = 1;  ///< of the counter-based RNG (bvhsim/traversal/random.h)
    /// T and theta_delta (docs/traversal.md §2-3). T = 0: the exact render (the baseline
    /// instruction).
    traversal::LodPolicy policy;
    /// Ray origins are offset along the normal by this fraction of the scene diagonal.
    float origin_offset = 1e-4f;

    // Ambient occlusion (the paper's AO experiments, Fig. 6-8).
    int ao_rays = 4;         ///< AO rays per camera hit
    float ao_length = 1.0f;  ///< AO ray length in scene units
    float ao_width = 0.0f;   ///< cone radius at the AO origin (the paper: 0)

    // Path tracing.
    int max_bounces = 4;      ///< path vertices after the camera hit (0: direct light only)
    int rr_start_bounce = 3;  ///< Russian roulette from this bounce on
    /// A vertex whose GGX lobe was sampled on a surface with roughness below this is a
    /// specular bounce (keeps the cone angle, docs/traversal.md §2-3); every other vertex is
    /// diffuse.
    float specular_roughness = 0.3f;
    bool area_weighted = false;  ///< area-weighted proxy triangle pick (paper's future work)
    bool specular_layer = true;  ///< GGX layer on; off = pure Lambert (the white furnace)
    ShadowCone shadow_cone = ShadowCone::kExact;
    /// What escaped rays gather (environment.h); kAuto is resolved per scene.
    Environment environment;
};

/// A tile frame's timing (render/src/tile_timing.h): its modeled cost per ray type and bounce,
/// its frame report, its sensitivity cycles, and its density plan as stats.json gives it.
struct TileTiming {
    RenderCost cost;
    std::optional<timing::TimingReport> timing;
    std::vector<uint64_t> sensitivity_cycles;
    bool with_sensitivity = false;
    nlohmann::ordered_json density;
};
/// Tile frames by their settings without the seed.
using TileTimingCache = std::map<std::string, TileTiming>;

/// What the renderers trace against: the scene, its BVH, and a backend.
struct RenderContext {
    const scene::Scene* scene = nullptr;
    const bvh::BvhImage* image = nullptr;
    traversal::TraversalBackend* backend = nullptr;
    float scene_size = 1.0f;  ///< bounds diagonal
    unsigned threads = 0;     ///< host shading threads (0: all cores)
    /// Built on demand for area-weighted proxy sampling (its memory is reported).
    std::shared_ptr<const traversal::AreaWeightedSampler> area_sampler;
    /// When set, every batch's instruction streams run through the timing model and its
    /// modeled cycles are booked per ray type (RayCost::cycles).
    const timing::TimingConfig* timing = nullptr;
    /// With timing: the configurations each render's frame is also timed with, in order
    /// (timing::sensitivity_variants), for the band of relative cycles.
    const std::vector<timing::SensitivityVariant>* sensitivity = nullptr;
    /// With timing: which rays are timed (isa_model/timing/README.md, "Ray density"): kFrame,
    /// the tile frame of the render's 1920x1080-density frame (render/src/tile_timing.h), or
    /// kRun, the render's own rays.
    traversal::TimingDensity density = traversal::TimingDensity::kFrame;
    /// Pixels of the frame the density rule's tiles are cut from (1920 x 1080; tests: less).
    size_t density_frame_pixels = 1920 * 1080;
    /// Rays a tile frame traces at once (render/src/tile_timing.h: its passes go in pieces, so
    /// that memory holds one piece's rays and streams; the result is the same bits for any).
    size_t tile_piece_rays = 65536;
    /// Where renders that differ only in their seed share their tile frame (none: each render
    /// traces its own).
    std::shared_ptr<TileTimingCache> tile_cache;
    /// When set, called with every traced batch and its instruction streams (for traces).
    std::function<void(RayType type, int bounce, std::span<const BvhTraversalRay> rays,
                       const traversal::TraversalResult& result)>
        on_batch;
};

/// Area-weighted sampler over the BVH-order triangles of a scene (8 bytes per triangle).
std::shared_ptr<const traversal::AreaWeightedSampler> make_area_sampler(const scene::Scene& scene,
                                                                        const bvh::BvhImage& image);

/// Throws std::invalid_argument naming the first setting out of range.
void check_settings(const RenderSettings& settings);

/// The AO length: the value of --ao-length, or 0.1 x the scene diagonal when it is "auto";
/// std::invalid_argument for anything else than a positive finite length.
float resolve_ao_length(const std::string& text, float scene_size);

}  // namespace bvhsim::render
