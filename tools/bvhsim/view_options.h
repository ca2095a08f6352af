// view_options.h: where the camera stands, shared by every subcommand that traces rays from
// a camera (render, sweep, trace record, traverse, timing):
//   --view NAME                       a named view of a built-in scene (`bvhsim scenes`)
//   --camera EX,EY,EZ,TX,TY,TZ,FOV    eye, target and vertical field of view in degrees
//   --camera gltf:N                   a glTF file's N-th camera (node order, from 0)
// Without either: the scene's first named view, the file's first camera, or (a file without
// a camera) a framing in which the geometry fills the image.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "bvhsim/scene/scene.h"

namespace bvhsim::cli {

/// What the options asked for (both empty: the default view).
struct ViewRequest {
    std::string view;    ///< --view NAME
    std::string camera;  ///< --camera text
};

/// An explicit --camera: a glTF camera index, or eye, target and field of view.
struct CameraSpec {
    bool gltf = false;
    int gltf_index = 0;
    scene::View view;  ///< when !gltf; named "camera"
};

void add_view_options(OptionParser& options);

/// The request the options make; checks --camera's syntax and values (before any work).
ViewRequest view_request_from(const OptionParser& options);

/// Parses --camera text; throws UsageError (one line) for a malformed or degenerate camera.
CameraSpec parse_camera_spec(const std::string& text);

/// Sets scene.camera from the request for an image of `aspect` (width / height) and returns
/// the view in effect. Throws UsageError for an unknown view name or camera index.
scene::View apply_view(scene::Scene& scene, const ViewRequest& request, float aspect);

/// {name, eye, target, fov_degrees}.
nlohmann::ordered_json view_json(const scene::View& view);

}  // namespace bvhsim::cli
