#include "view_options.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <vector>

namespace bvhsim::cli {

namespace {

constexpr const char* kCameraSyntax = "--camera expects EX,EY,EZ,TX,TY,TZ,FOV or gltf:N";

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string view_names(const scene::Scene& scene) {
    std::string names;
    for (const scene::View& v : scene.views) names += (names.empty() ? "" : ", ") + v.name;
    return names.empty() ? "none" : names;
}

/// The view of a camera (a glTF camera or a framing): its target one unit ahead.
scene::View view_of(const std::string& name, const scene::Camera& camera) {
    return {name, camera.position, camera.position + camera.look_direction,
            camera.vertical_fov_degrees};
}

CameraSpec parse_gltf_index(const std::string& text, const std::string& digits) {
    CameraSpec spec;
    spec.gltf = true;
    const auto [end, error] =
        std::from_chars(digits.data(), digits.data() + digits.size(), spec.gltf_index);
    if (digits.empty() || error != std::errc() || end != digits.data() + digits.size() ||
        spec.gltf_index < 0)
        throw UsageError(std::string(kCameraSyntax) + " (N a camera index from 0), got '" + text +
                         "'");
    return spec;
}

}  // namespace

void add_view_options(OptionParser& options) {
    options
        .value("view", "NAME",
               "a named view of a built-in scene (bvhsim scenes lists them); A, B, ... are its "
               "first, second, ... view")
        .value("camera", "E,T,FOV|gltf:N",
               "EX,EY,EZ,TX,TY,TZ,FOV: eye, target, vertical field of view in degrees; or "
               "gltf:N: the file's N-th camera (node order, from 0)");
}

CameraSpec parse_camera_spec(const std::string& text) {
    if (text.rfind("gltf:", 0) == 0) return parse_gltf_index(text, text.substr(5));
    std::vector<float> numbers;
    std::stringstream items(text);
    for (std::string item; std::getline(items, item, ',');) {
        float value = 0.0f;
        const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), value);
        if (item.empty() || error != std::errc() || end != item.data() + item.size() ||
            !std::isfinite(value))
            throw UsageError(std::string(kCameraSyntax) + " (finite numbers), got '" + text + "'");
        numbers.push_back(value);
    }
    if (numbers.size() != 7)
        throw UsageError(std::string(kCameraSyntax) + " (7 numbers), got '" + text + "'");
    CameraSpec spec;
    spec.view = {"camera",
                 {numbers[0], numbers[1], numbers[2]},
                 {numbers[3], numbers[4], numbers[5]},
                 numbers[6]};
    if (spec.view.eye == spec.view.target)
        throw UsageError("--camera: the eye and the target are the same point");
    if (!finite(spec.view.target - spec.view.eye))
        throw UsageError("--camera: the eye and the target are too far apart");
    if (!(spec.view.fov_degrees > 0.0f && spec.view.fov_degrees < 180.0f))
        throw UsageError("--camera: the field of view must be in (0, 180) degrees, got " +
                         std::to_string(spec.view.fov_degrees));
    return spec;
}

ViewRequest view_request_from(const OptionParser& options) {
    ViewRequest request;
    if (options.has("view")) request.view = options.get("view");
    if (options.has("camera")) request.camera = options.get("camera");
    if (options.has("view") && request.view.empty()) throw UsageError("--view is empty");
    if (!request.view.empty() && !request.camera.empty())
        throw UsageError("give --view or --camera, not both");
    if (!request.camera.empty()) parse_camera_spec(request.camera);
    return request;
}

scene::View apply_view(scene::Scene& scene, const ViewRequest& request, float aspect) {
    scene::View view;
    if (!request.camera.empty()) {
        const CameraSpec spec = parse_camera_spec(request.camera);
        if (!spec.gltf) {
            scene.camera = scene::camera_of(spec.view, aspect);
            return spec.view;
        }
        if (static_cast<std::size_t>(spec.gltf_index) >= scene.file_cameras.size())
            throw UsageError("--camera " + request.camera + ": scene '" + scene.name + "' has " +
                             std::to_string(scene.file_cameras.size()) + " glTF camera(s)");
        scene.camera = scene.file_cameras[spec.gltf_index];
        return view_of(request.camera, scene.camera);
    }
    if (!request.view.empty()) {
        for (const scene::View& named : scene.views) {
            if (named.name != request.view) continue;
            scene.camera = scene::camera_of(named, aspect);
            return named;
        }
        // The paper names its views A and B: a single capital letter is the scene's n-th view.
        const char letter = request.view.size() == 1 ? request.view[0] : '\0';
        const auto index = static_cast<std::size_t>(letter - 'A');
        if (letter >= 'A' && letter <= 'Z' && index < scene.views.size()) {
            scene.camera = scene::camera_of(scene.views[index], aspect);
            return scene.views[index];
        }
        throw UsageError("--view: scene '" + scene.name + "' has no view '" + request.view +
                         "' (views: " + view_names(scene) + ")");
    }
    if (!scene.views.empty()) {
        scene.camera = scene::camera_of(scene.views.front(), aspect);
        return scene.views.front();
    }
    if (!scene.file_cameras.empty()) return view_of("gltf:0", scene.camera);
    // A file without a camera: fit its bounds to this image's aspect.
    scene.camera = scene::framing_camera(scene::scene_bounds(scene),
                                         scene.camera.vertical_fov_degrees, aspect);
    return view_of("framing", scene.camera);
}

nlohmann::ordered_json view_json(const scene::View& view) {
    return {{"name", view.name},
            {"eye", {view.eye.x, view.eye.y, view.eye.z}},
            {"target", {view.target.x, view.target.y, view.target.z}},
            {"fov_degrees", view.fov_degrees}};
}

}  // namespace bvhsim::cli
