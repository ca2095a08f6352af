// render_session.h: the CLI's side of a render session (bvhsim/render/render_session.h): the
// --backend check, and renders with a progress bar line.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "bvhsim/render/render_session.h"
#include "bvhsim/traversal/traversal_backend.h"
#include "progress_bar.h"
#include "scene_setup.h"

namespace bvhsim::cli {

using render::RenderSession;

/// Makes the backend first (a bad name fails before the scene loads, as a --backend usage
/// error), then opens the session (bvhsim/render/render_session.h; `coverage_table` as there).
std::unique_ptr<RenderSession> open_render_session(const std::string& scene,
                                                   const std::string& backend, unsigned threads,
                                                   bool area_weighted, const ViewRequest& view = {},
                                                   float aspect = 16.0f / 9.0f,
                                                   const bvh::NodeFormat& format = {},
                                                   bool coverage_table = false);

using render::render_context_with_progress;
using render::render_with_progress;

}  // namespace bvhsim::cli
