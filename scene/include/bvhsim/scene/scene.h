// scene.h: the scene model every later stage reads (docs/architecture.md §1, docs/instruction.md
// §14, docs/traversal.md §2-3).
//
// An indexed triangle mesh in world space (node transforms already applied), one material per
// triangle (glTF 2.0 metallic-roughness, spec §3.9.2), decoded textures and one camera. The BVH
// builder reads positions and triangles; the renderers read normals, UVs, materials and
// textures through the BVH-order -> original-triangle map that the BVH keeps.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "bvhsim/scene/texture.h"

namespace bvhsim::scene {

/// An axis-aligned box; empty() until something is added.
struct Bounds {
    glm::vec3 min{std::numeric_limits<float>::infinity()};
    glm::vec3 max{-std::numeric_limits<float>::infinity()};

    void extend(glm::vec3 point) {
        min = glm::min(min, point);
        max = glm::max(max, point);
    }
    bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
    glm::vec3 center() const { return (min + max) * 0.5f; }
    glm::vec3 extent() const { return max - min; }
};

/// glTF 2.0 metallic-roughness material (spec §3.9.2). Texture indices refer to
/// Scene::textures, -1 = none. Colours are linear; textures hold sRGB-encoded base colour and
/// emissive values as in the file (Texture::srgb says so).
struct Material {
    std::string name;
    glm::vec4 base_color_factor{1.0f};
    int base_color_texture = -1;
    float metallic = 1.0f;   ///< glTF default 1
    float roughness = 1.0f;  ///< glTF default 1
    glm::vec3 emissive_factor{0.0f};
    int emissive_texture = -1;

    /// Emissive per docs/instruction.md §14 (the emissive mask): the emissive factor is nonzero.
    /// glTF multiplies the emissive texture by the factor (spec §3.9.4), so a texture alone with a
    /// zero factor emits nothing.
    bool is_emissive() const {
        return emissive_factor.x > 0.0f || emissive_factor.y > 0.0f || emissive_factor.z > 0.0f;
    }
};

/// A pinhole camera in world space. glTF cameras look down their node's -Z with +Y up
/// (spec §3.10).
struct Camera {
    glm::vec3 position{0.0f, 0.0f, 5.0f};
    glm::vec3 look_direction{0.0f, 0.0f, -1.0f};  ///< unit length
    glm::vec3 up{0.0f, 1.0f, 0.0f};               ///< unit length, orthogonal to look_direction
    float vertical_fov_degrees = 45.0f;
    float aspect = 16.0f / 9.0f;  ///< width / height
};

/// A named viewpoint of a scene (the paper's views A and B): eye, target, vertical field of
/// view, +Y up.
struct View {
    std::string name;
    glm::vec3 eye{0.0f, 0.0f, 5.0f};
    glm::vec3 target{0.0f};
    float fov_degrees = 45.0f;
};

/// The three KHR_lights_punctual light types (extension README, "Light Types").
enum class LightType { kPoint, kSpot, kDirectional };

/// A KHR_lights_punctual light placed by its node (world space). Units as the extension
/// defines them: point and spot lights emit `intensity` candela, a directional light gives
/// `intensity` lux; the renderer treats candela, lux and the emissive nits of
/// KHR_materials_emissive_strength as one radiometric scale (docs/traversal.md §5).
struct PunctualLight {
    LightType type = LightType::kPoint;
    glm::vec3 color{1.0f};  ///< linear RGB, each in [0, 1]
    float intensity = 1.0f;
    float range = 0.0f;  ///< > 0: the light reaches this far; 0: infinite (the default)
    float inner_cone_radians = 0.0f;         ///< spot only: full intensity inside
    float outer_cone_radians = 0.7853982f;   ///< spot only: nothing outside (default pi/4)
    glm::vec3 position{0.0f};                ///< point and spot
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  ///< unit; where the light points (node's -Z)
};

/// Vertex indices of one triangle into the Scene's vertex arrays.
struct TriangleIndices {
    std::uint32_t a, b, c;
};

/// A whole scene. Vertex arrays have one entry per vertex; normals and UVs always have the
/// same length as positions (a zero normal = "use the geometric normal", a missing UV = 0,0).
struct Scene {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> uvs;
    std::vector<TriangleIndices> triangles;
    std::vector<std::uint32_t> triangle_materials;  ///< one per triangle, into materials
    std::vector<Material> materials;
    std::vector<Texture> textures;
    Camera camera;
    /// Named views (built-in scenes; the first is `camera`). Not in the fingerprint.
    std::vector<View> views;
    /// glTF files: every perspective camera placed by a node, in node order (`camera` is the
    /// first, when there is one). Not in the fingerprint.
    std::vector<Camera> file_cameras;
    /// glTF files: every KHR_lights_punctual light placed by a node, in node order. In the
    /// fingerprint when there is one.
    std::vector<PunctualLight> lights;

    std::size_t triangle_count() const { return triangles.size(); }
    bool triangle_is_emissive(std::size_t triangle) const {
        return materials[triangle_materials[triangle]].is_emissive();
    }
    /// The three corners of a triangle.
    glm::vec3 vertex(std::size_t triangle, int corner) const {
        const TriangleIndices& t = triangles[triangle];
        return positions[corner == 0 ? t.a : corner == 1 ? t.b : t.c];
    }
};

/// Bounds of every vertex that a triangle uses.
Bounds scene_bounds(const Scene& scene);

/// Whether anything lights the scene: an emissive triangle or a punctual light.
bool has_light(const Scene& scene);

/// One flag per triangle (original order): 1 when its material emits.
std::vector<std::uint8_t> emissive_flags(const Scene& scene);

/// A camera that frames `bounds` with the given field of view, looking at the centre from
/// the front (+Z), a little above.
Camera default_camera(const Bounds& bounds, float vertical_fov_degrees = 45.0f,
                      float aspect = 16.0f / 9.0f);

/// A camera at `eye` looking at `target`, +Y up (+Z up when looking straight up or down).
/// The caller checks eye != target.
Camera look_at_camera(glm::vec3 eye, glm::vec3 target, float vertical_fov_degrees,
                      float aspect = 16.0f / 9.0f);

/// The camera of a view.
Camera camera_of(const View& view, float aspect = 16.0f / 9.0f);

/// A camera looking along the default direction (from +Z, a little above) whose image the
/// projected box `bounds` fills: its eight corners' projection touches the image's edges in
/// one axis and lies within it in the other.
Camera framing_camera(const Bounds& bounds, float vertical_fov_degrees = 45.0f,
                      float aspect = 16.0f / 9.0f);

/// A 64-bit hash of the geometry, materials and camera (for determinism checks).
std::uint64_t scene_fingerprint(const Scene& scene);

/// Checks the invariants above (array sizes, index ranges, finite positions, material
/// indices); throws std::runtime_error naming the first problem.
void check_scene(const Scene& scene);

}  // namespace bvhsim::scene
