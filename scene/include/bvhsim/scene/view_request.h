// view_request.h: where the camera stands, as a user asks for it (the CLI's --view and
// --camera, a sweep's view list):
//   NAME                              a named view of a built-in scene (A, B, ...: the n-th)
//   EX,EY,EZ,TX,TY,TZ,FOV             eye, target and vertical field of view in degrees
//   gltf:N                            a glTF file's N-th camera (node order, from 0)
// Without either: the scene's first named view, the file's first camera, or (a file without
// a camera) a framing in which the geometry fills the image.
#pragma once

#include <string>

#include "bvhsim/scene/scene.h"

namespace bvhsim::scene {

/// What was asked for (both empty: the default view).
struct ViewRequest {
    std::string view;    ///< --view NAME
    std::string camera;  ///< --camera text
};

/// An explicit camera: a glTF camera index, or eye, target and field of view.
struct CameraSpec {
    bool gltf = false;
    int gltf_index = 0;
    View view;  ///< when !gltf; named "camera"
};

/// Parses camera text; throws std::invalid_argument (one line, naming --camera) for a
/// malformed or degenerate camera.
CameraSpec parse_camera_spec(const std::string& text);

/// Sets scene.camera from the request for an image of `aspect` (width / height) and returns
/// the view in effect. Throws std::invalid_argument for an unknown view name or camera index.
View apply_view(Scene& scene, const ViewRequest& request, float aspect);

}  // namespace bvhsim::scene
