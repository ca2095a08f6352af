// scene.cpp: scene-wide helpers (bounds, emissive flags, default camera, checks, hash).
#include "bvhsim/scene/scene.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "bvhsim/scene/fingerprint.h"

namespace bvhsim::scene {

Bounds scene_bounds(const Scene& scene) {
    Bounds bounds;
    for (const TriangleIndices& t : scene.triangles) {
        bounds.extend(scene.positions[t.a]);
        bounds.extend(scene.positions[t.b]);
        bounds.extend(scene.positions[t.c]);
    }
    return bounds;
}

std::vector<std::uint8_t> emissive_flags(const Scene& scene) {
    std::vector<std::uint8_t> material_emits(scene.materials.size());
    for (std::size_t m = 0; m < scene.materials.size(); ++m)
        material_emits[m] = scene.materials[m].is_emissive() ? 1 : 0;
    std::vector<std::uint8_t> flags(scene.triangle_count());
    for (std::size_t t = 0; t < flags.size(); ++t)
        flags[t] = material_emits[scene.triangle_materials[t]];
    return flags;
}

bool has_light(const Scene& scene) {
    if (!scene.lights.empty()) return true;
    for (std::size_t t = 0; t < scene.triangle_count(); ++t)
        if (scene.triangle_is_emissive(t)) return true;
    return false;
}

Camera default_camera(const Bounds& bounds, float vertical_fov_degrees, float aspect) {
    Camera camera;
    camera.vertical_fov_degrees = vertical_fov_degrees;
    camera.aspect = aspect;
    const glm::vec3 center = bounds.empty() ? glm::vec3(0.0f) : bounds.center();
    float radius = bounds.empty() ? 1.0f : 0.5f * glm::length(bounds.extent());
    if (!(radius > 0.0f) || !std::isfinite(radius)) radius = 1.0f;
    // The bounding sphere fits the narrower of the two fields of view.
    const float half_fov = glm::radians(vertical_fov_degrees) * 0.5f;
    const float half_narrow = aspect >= 1.0f ? half_fov : std::atan(std::tan(half_fov) * aspect);
    const float distance = radius / std::sin(half_narrow);
    const glm::vec3 toward_camera = glm::normalize(glm::vec3(0.0f, 0.25f, 1.0f));
    camera.position = center + toward_camera * distance;
    camera.look_direction = -toward_camera;
    camera.up = glm::normalize(glm::cross(
        glm::cross(camera.look_direction, glm::vec3(0.0f, 1.0f, 0.0f)), camera.look_direction));
    return camera;
}

Camera look_at_camera(glm::vec3 eye, glm::vec3 target, float vertical_fov_degrees, float aspect) {
    Camera camera;
    camera.position = eye;
    camera.look_direction = glm::normalize(target - eye);
    glm::vec3 right = glm::cross(camera.look_direction, glm::vec3(0, 1, 0));
    if (glm::length(right) < 1e-6f) right = glm::cross(camera.look_direction, glm::vec3(0, 0, 1));
    camera.up = glm::cross(glm::normalize(right), camera.look_direction);
    camera.vertical_fov_degrees = vertical_fov_degrees;
    camera.aspect = aspect;
    return camera;
}

Camera camera_of(const View& view, float aspect) {
    return look_at_camera(view.eye, view.target, view.fov_degrees, aspect);
}

Camera framing_camera(const Bounds& bounds, float vertical_fov_degrees, float aspect) {
    Camera camera = default_camera(bounds, vertical_fov_degrees, aspect);
    if (bounds.empty()) return camera;
    // Pinhole projection (as traversal::camera_rays): x_image = dot(p, right) / (depth * tan_h *
    // aspect), y_image = dot(p, up) / (depth * tan_h), both in [-1, 1] inside the image.
    const glm::vec3 forward = camera.look_direction, up = camera.up;
    const glm::vec3 right = glm::cross(forward, up);
    const float tan_y = std::tan(glm::radians(vertical_fov_degrees) * 0.5f);
    const float tan_x = tan_y * aspect;
    const glm::vec3 center = bounds.center();
    // The distance along -forward from the centre at which every corner is inside: for each
    // corner c (offset o from the centre), depth = d + dot(o, forward) must satisfy
    // |dot(o, right)| <= depth * tan_x and |dot(o, up)| <= depth * tan_y.
    float distance = 0.0f;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p(corner & 1 ? bounds.max.x : bounds.min.x,
                          corner & 2 ? bounds.max.y : bounds.min.y,
                          corner & 4 ? bounds.max.z : bounds.min.z);
        const glm::vec3 o = p - center;
        const float along = glm::dot(o, forward);
        distance = std::max(distance, std::abs(glm::dot(o, right)) / tan_x - along);
        distance = std::max(distance, std::abs(glm::dot(o, up)) / tan_y - along);
    }
    if (!(distance > 0.0f) || !std::isfinite(distance)) return camera;
    camera.position = center - forward * distance;
    return camera;
}

namespace {

void check_vertex_arrays(const Scene& scene) {
    if (scene.normals.size() != scene.positions.size() ||
        scene.uvs.size() != scene.positions.size())
        throw std::runtime_error("scene '" + scene.name +
                                 "': normals/uvs do not match the positions");
    for (std::size_t v = 0; v < scene.positions.size(); ++v) {
        const glm::vec3& p = scene.positions[v];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            throw std::runtime_error("scene '" + scene.name + "': vertex " + std::to_string(v) +
                                     " has a non-finite position");
    }
}

void check_triangles(const Scene& scene) {
    if (scene.triangles.empty())
        throw std::runtime_error("scene '" + scene.name + "' has no triangles");
    if (scene.triangle_materials.size() != scene.triangles.size())
        throw std::runtime_error("scene '" + scene.name + "': one material per triangle needed");
    const std::size_t vertex_count = scene.positions.size();
    for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
        const TriangleIndices& tri = scene.triangles[t];
        if (tri.a >= vertex_count || tri.b >= vertex_count || tri.c >= vertex_count)
            throw std::runtime_error("scene '" + scene.name + "': triangle " + std::to_string(t) +
                                     " has a vertex index out of range");
        if (scene.triangle_materials[t] >= scene.materials.size())
            throw std::runtime_error("scene '" + scene.name + "': triangle " + std::to_string(t) +
                                     " has a material out of range");
    }
}

void check_materials(const Scene& scene) {
    const int texture_count = static_cast<int>(scene.textures.size());
    for (const Material& m : scene.materials)
        if (m.base_color_texture >= texture_count || m.emissive_texture >= texture_count)
            throw std::runtime_error("scene '" + scene.name + "': material '" + m.name +
                                     "' refers to a missing texture");
}

}  // namespace

void check_scene(const Scene& scene) {
    check_vertex_arrays(scene);
    check_triangles(scene);
    check_materials(scene);
}

std::uint64_t scene_fingerprint(const Scene& scene) {
    std::vector<std::uint64_t> parts = {
        fingerprint_of(std::span(scene.positions)),
        fingerprint_of(std::span(scene.normals)),
        fingerprint_of(std::span(scene.uvs)),
        fingerprint_of(std::span(scene.triangles)),
        fingerprint_of(std::span(scene.triangle_materials)),
        fingerprint_of(std::span(&scene.camera, 1)),
    };
    for (const Material& m : scene.materials) {
        const float values[] = {m.base_color_factor.x,
                                m.base_color_factor.y,
                                m.base_color_factor.z,
                                m.base_color_factor.w,
                                m.metallic,
                                m.roughness,
                                m.emissive_factor.x,
                                m.emissive_factor.y,
                                m.emissive_factor.z};
        parts.push_back(fingerprint_of(std::span(values)));
    }
    for (const Texture& t : scene.textures) parts.push_back(fingerprint_of(std::span(t.rgba8)));
    // Only when there are lights, so that scenes without them keep their fingerprints.
    for (const PunctualLight& l : scene.lights) {
        const float values[] = {static_cast<float>(l.type),
                                l.color.x,
                                l.color.y,
                                l.color.z,
                                l.intensity,
                                l.range,
                                l.inner_cone_radians,
                                l.outer_cone_radians,
                                l.position.x,
                                l.position.y,
                                l.position.z,
                                l.direction.x,
                                l.direction.y,
                                l.direction.z};
        parts.push_back(fingerprint_of(std::span(values)));
    }
    return combine_fingerprints(parts);
}

}  // namespace bvhsim::scene
