#include "view_options.h"

namespace bvhsim::cli {

void add_view_options(OptionParser& options) {
    options
        .value("view", "NAME",
               "a named view of a built-in scene (bvhsim scenes lists them); A, B, ... are its "
               "first, second, ... view")
        .value("camera", "E,T,FOV|gltf:N",
               "EX,EY,EZ,TX,TY,TZ,FOV: eye, target, vertical field of view in degrees; or "
               "gltf:N: the file's N-th camera (node order, from 0)");
}

ViewRequest view_request_from(const OptionParser& options) {
    ViewRequest request;
    if (options.has("view")) request.view = options.get("view");
    if (options.has("camera")) request.camera = options.get("camera");
    if (options.has("view") && request.view.empty()) throw UsageError("--view is empty");
    if (!request.view.empty() && !request.camera.empty())
        throw UsageError("give --view or --camera, not both");
    if (!request.camera.empty()) scene::parse_camera_spec(request.camera);
    return request;
}

}  // namespace bvhsim::cli
