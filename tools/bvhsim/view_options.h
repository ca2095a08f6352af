// view_options.h: the --view and --camera options (bvhsim/scene/view_request.h), shared by
// every subcommand that traces rays from a camera (render, sweep, trace record, traverse,
// timing):
//   --view NAME                       a named view of a built-in scene (`bvhsim scenes`)
//   --camera EX,EY,EZ,TX,TY,TZ,FOV    eye, target and vertical field of view in degrees
//   --camera gltf:N                   a glTF file's N-th camera (node order, from 0)
// Without either: the scene's first named view, the file's first camera, or (a file without
// a camera) a framing in which the geometry fills the image.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "bvhsim/render/render_report.h"
#include "bvhsim/scene/view_request.h"
#include "cli_args.h"

namespace bvhsim::cli {

using scene::ViewRequest;

void add_view_options(OptionParser& options);

/// The request the options make; checks --camera's syntax and values (before any work).
ViewRequest view_request_from(const OptionParser& options);

using render::view_json;

}  // namespace bvhsim::cli
