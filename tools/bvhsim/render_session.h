// render_session.h: a loaded scene with its BVH, a traversal backend and the render context
// over them, shared by `bvhsim render` and `bvhsim sweep` (so a sweep builds each scene once).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "bvhsim/traversal/traversal_backend.h"
#include "progress_bar.h"
#include "scene_setup.h"
#include "bvhsim/timing/sensitivity.h"
#include "bvhsim/timing/timing_config.h"
#include "bvhsim/render/renderers.h"

namespace bvhsim::cli {

struct RenderSession {
    PreparedScene prepared;
    std::unique_ptr<traversal::TraversalBackend> backend;
    render::RenderContext context;
    std::optional<timing::TimingConfig> timing;  ///< set: modeled cycles in the stats
    /// With --sensitivity: the variants of `timing`, timed beside the exact and LOD renders
    /// (render_with_progress).
    std::vector<timing::SensitivityVariant> sensitivity;
};

/// Makes the backend first (a bad name fails before the scene loads), then loads and builds.
/// `view` and `aspect` (the image's width / height) point the camera (view_options.h).
std::unique_ptr<RenderSession> open_render_session(const std::string& scene,
                                                   const std::string& backend, unsigned threads,
                                                   bool area_weighted, const ViewRequest& view = {},
                                                   float aspect = 16.0f / 9.0f);

/// Renders `context` (the session's, or a copy with some of it switched off) with a progress
/// bar line "label", the render counting as one unit after `done_before` of `total`.
render::RenderResult render_context_with_progress(const render::RenderContext& context,
                                                  const render::RenderSettings& settings,
                                                  ProgressBar& bar, const std::string& label,
                                                  double done_before, double total);

/// Renders with a progress bar line "label". With `band` (and --sensitivity) the frame is also
/// timed under each sensitivity variant; the noise floor, whose cycles are never compared, is
/// rendered without.
render::RenderResult render_with_progress(const RenderSession& session,
                                          const render::RenderSettings& settings, ProgressBar& bar,
                                          const std::string& label, double done_before,
                                          double total, bool band = true);

}  // namespace bvhsim::cli
