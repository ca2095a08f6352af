#include "bvhsim/scene/view_request.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace bvhsim::scene {

namespace {

constexpr const char* kCameraSyntax = "--camera expects EX,EY,EZ,TX,TY,TZ,FOV or gltf:N";

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string view_names(const Scene& scene) {
    std::string names;
    for (const View& v : scene.views) names += (names.empty() ? "" : ", ") + v.name;
    return names.empty() ? "none" : names;
}

/// The view of a camera (a glTF camera or a framing): its target one unit ahead.
View view_of(const std::string& name, const Camera& camera) {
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
        throw std::invalid_argument(std::string(kCameraSyntax) +
                                    " (N a camera index from 0), got '" + text + "'");
    return spec;
}

}  // namespace

CameraSpec parse_camera_spec(const std::string& text) {
    if (text.rfind("gltf:", 0) == 0) return parse_gltf_index(text, text.substr(5));
    std::vector<float> numbers;
    std::stringstream items(text);
    for (std::string item; std::getline(items, item, ',');) {
        float value = 0.0f;
        const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), value);
        if (item.empty() || error != std::errc() || end != item.data() + item.size() ||
            !std::isfinite(value))
            throw std::invalid_argument(std::string(kCameraSyntax) + " (finite numbers), got '" +
                                        text + "'");
        numbers.push_back(value);
    }
    if (numbers.size() != 7)
        throw std::invalid_argument(std::string(kCameraSyntax) + " (7 numbers), got '" + text +
                                    "'");
    CameraSpec spec;
    spec.view = {"camera",
                 {numbers[0], numbers[1], numbers[2]},
                 {numbers[3], numbers[4], numbers[5]},
                 numbers[6]};
    if (spec.view.eye == spec.view.target)
        throw std::invalid_argument("--camera: the eye and the target are the same point");
    if (!finite(spec.view.target - spec.view.eye))
        throw std::invalid_argument("--camera: the eye and the target are too far apart");
    if (!(spec.view.fov_degrees > 0.0f && spec.view.fov_degrees < 180.0f))
        throw std::invalid_argument(
            "--camera: the field of view must be in (0, 180) degrees, got " +
            std::to_string(spec.view.fov_degrees));
    return spec;
}

View apply_view(Scene& scene, const ViewRequest& request, float aspect) {
    View view;
    if (!request.camera.empty()) {
        const CameraSpec spec = parse_camera_spec(request.camera);
        if (!spec.gltf) {
            scene.camera = camera_of(spec.view, aspect);
            return spec.view;
        }
        if (static_cast<std::size_t>(spec.gltf_index) >= scene.file_cameras.size())
            throw std::invalid_argument("--camera " + request.camera + ": scene '" + scene.name +
                                        "' has " + std::to_string(scene.file_cameras.size()) +
                                        " glTF camera(s)");
        scene.camera = scene.file_cameras[spec.gltf_index];
        return view_of(request.camera, scene.camera);
    }
    if (!request.view.empty()) {
        for (const View& named : scene.views) {
            if (named.name != request.view) continue;
            scene.camera = camera_of(named, aspect);
            return named;
        }
        // The paper names its views A and B: a single capital letter is the scene's n-th view.
        const char letter = request.view.size() == 1 ? request.view[0] : '\0';
        const auto index = static_cast<std::size_t>(letter - 'A');
        if (letter >= 'A' && letter <= 'Z' && index < scene.views.size()) {
            scene.camera = camera_of(scene.views[index], aspect);
            return scene.views[index];
        }
        throw std::invalid_argument("--view: scene '" + scene.name + "' has no view '" +
                                    request.view + "' (views: " + view_names(scene) + ")");
    }
    if (!scene.views.empty()) {
        scene.camera = camera_of(scene.views.front(), aspect);
        return scene.views.front();
    }
    if (!scene.file_cameras.empty()) return view_of("gltf:0", scene.camera);
    // A file without a camera: fit its bounds to this image's aspect.
    scene.camera = framing_camera(scene_bounds(scene), scene.camera.vertical_fov_degrees, aspect);
    return view_of("framing", scene.camera);
}

}  // namespace bvhsim::scene
