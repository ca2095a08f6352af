// render_options.h: the render options `bvhsim render` and `bvhsim sweep` share, declared
// once with their defaults and help, and their translation into render::RenderSettings.
#pragma once

#include <string>

#include "bvhsim/render/render_session.h"
#include "bvhsim/render/render_settings.h"
#include "cli_args.h"
#include "ray_options.h"

namespace bvhsim::cli {

/// Declares --spp, the ray options (ray_options.h, 4 AO rays per hit), --small-angle,
/// --max-bounces, --shadow-cone, ... (not the options a sweep lists: --scene, --mode, --angle,
/// --ao-length).
void add_render_options(OptionParser& options);

/// The settings those options give (mode, angle and AO length left at their defaults);
/// throws UsageError for a value out of range.
render::RenderSettings render_settings_from(const OptionParser& options);

/// Declares --lod-policy NAME[:PARAM=V,...] (docs/lod_policies.md; default paper).
void add_lod_policy_option(OptionParser& options);

/// The --lod-policy given; throws UsageError with the parser's one-line message.
traversal::AcceptPolicy lod_policy_from(const OptionParser& options);

/// `bvhsim render`'s settings: render_settings_from with --mode, --angle and --lod-policy, and
/// --ao-length checked (settle_for_scene resolves it); throws UsageError.
render::RenderSettings lone_render_settings_from(const OptionParser& options);

/// The AO length (--ao-length) and the environment of `settings` for the session's scene; a
/// warning on stderr when path tracing falls back to the default sky.
void settle_for_scene(render::RenderSettings& settings, const OptionParser& options,
                      const render::RenderSession& session);

using render::resolve_ao_length;

}  // namespace bvhsim::cli
