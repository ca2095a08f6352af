// render_session.h: a loaded scene with its BVH, a traversal backend and the render context
// over them, shared by `bvhsim render`, `bvhsim sweep` and `bvhsim visits` (so a sweep builds
// each scene once).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bvhsim/bvh/node_format.h"
#include "bvhsim/bvh/prepared_scene.h"
#include "bvhsim/render/progress.h"
#include "bvhsim/render/renderers.h"
#include "bvhsim/timing/sensitivity.h"
#include "bvhsim/timing/timing_config.h"
#include "bvhsim/traversal/density_tiles.h"
#include "bvhsim/traversal/traversal_backend.h"

namespace bvhsim::render {

struct RenderSession {
    bvh::PreparedScene prepared;
    bvh::NodeFormat format;  ///< the node formats of prepared.build
    std::unique_ptr<traversal::TraversalBackend> backend;
    RenderContext context;
    std::optional<timing::TimingConfig> timing;  ///< set: modeled cycles in the stats
    /// With --sensitivity: the variants of `timing`, timed beside the exact and LOD renders.
    std::vector<timing::SensitivityVariant> sensitivity;
};

/// Loads and builds `scene` (its camera pointed as `view` asks for an image of `aspect`) and
/// sets up the render context on `backend`, with the area-weighted light sampler if asked.
/// `coverage_table`: build the coverage table too (for the coverage LOD policy, which reads
/// every coverage as full without it: bvh::BuildConfig::coverage_table).
std::unique_ptr<RenderSession> open_render_session(
    std::unique_ptr<traversal::TraversalBackend> backend, const std::string& scene,
    unsigned threads, bool area_weighted, const scene::ViewRequest& view = {},
    float aspect = 16.0f / 9.0f, const bvh::NodeFormat& format = {}, bool coverage_table = false);

/// Times the session's renders with `timing` (none: untimed), on the rays `density` picks,
/// and with `sensitivity` also under each sensitivity variant of the configuration, plus, with
/// `policy_cycles_vary` (a run under a policy that adds LOD-test cycles), the policy-cost pair
/// (timing::add_policy_cycle_variants).
void set_timing(RenderSession& session, const std::optional<timing::TimingConfig>& timing,
                traversal::TimingDensity density, bool sensitivity,
                bool policy_cycles_vary = false);

/// Renders `context` (the session's, or a copy with some of it switched off) with a progress
/// bar line "label", the render counting as one unit after `done_before` of `total`.
RenderResult render_context_with_progress(const RenderContext& context,
                                          const RenderSettings& settings, Progress& progress,
                                          const std::string& label, double done_before,
                                          double total);

/// Renders with progress labelled "label". With `band` (and --sensitivity) the frame is also
/// timed under each sensitivity variant; the noise floor, whose cycles are never compared, is
/// rendered without.
RenderResult render_with_progress(const RenderSession& session, const RenderSettings& settings,
                                  Progress& progress, const std::string& label, double done_before,
                                  double total, bool band = true);

}  // namespace bvhsim::render
