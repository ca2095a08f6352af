// builtin_common.cpp: see builtin_common.h.
#include "builtin_common.h"

#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

namespace bvhsim::scene::builtin {

int add_texture(Scene& scene, Texture texture) {
    scene.textures.push_back(std::move(texture));
    return static_cast<int>(scene.textures.size() - 1);
}

std::uint32_t add_material(Scene& scene, std::string name, glm::vec3 base_color, float roughness,
                           float metallic, int texture, glm::vec3 emissive) {
    Material material;
    material.name = std::move(name);
    material.base_color_factor = glm::vec4(base_color, 1.0f);
    material.roughness = roughness;
    material.metallic = metallic;
    material.base_color_texture = texture;
    material.emissive_factor = emissive;
    scene.materials.push_back(material);
    return static_cast<std::uint32_t>(scene.materials.size() - 1);
}

Camera look_at(glm::vec3 position, glm::vec3 target, float vertical_fov_degrees, float aspect) {
    return look_at_camera(position, target, vertical_fov_degrees, aspect);
}

void set_views(Scene& scene, std::vector<View> views, float aspect) {
    scene.views = std::move(views);
    scene.camera = camera_of(scene.views.front(), aspect);
}

void add_plant(MeshBuilder& mesh, SplitMix64& random, glm::vec3 base, float height, int leaves,
               int leaf_steps) {
    mesh.reserve_more(static_cast<std::size_t>(leaves) * (leaf_steps + 1) * 3,
                      static_cast<std::size_t>(leaves) * leaf_steps * 4);
    const glm::mat4 outer = mesh.transform();
    for (int leaf = 0; leaf < leaves; ++leaf) {
        const float attach = height * (0.3f + 0.7f * random.uniform());
        const float yaw = random.uniform(0.0f, 2.0f * std::numbers::pi_v<float>);
        const float length = random.uniform(0.15f, 0.35f) * height;
        const float width = length * random.uniform(0.15f, 0.3f);
        const float droop = random.uniform(0.3f, 1.2f);
        glm::mat4 frame = glm::translate(glm::mat4(1.0f), base + glm::vec3(0, attach, 0));
        mesh.set_transform(outer * glm::rotate(frame, yaw, glm::vec3(0, 1, 0)));
        // A leaf blade along +X: lifted then drooping (a parabola), width tapering to the tip.
        mesh.grid(leaf_steps, 2, glm::vec2(1.0f),
                  [&](float u, float v, glm::vec3& p, glm::vec3& n) {
                      const float x = u * length;
                      const float y = x * (0.8f - droop * u);
                      const float half = width * std::sin(u * std::numbers::pi_v<float>) * 0.5f;
                      p = glm::vec3(x, y, (v - 0.5f) * 2.0f * half);
                      n = glm::normalize(glm::vec3(-(0.8f - 2.0f * droop * u), 1.0f, 0.0f));
                  });
    }
    mesh.set_transform(outer);
}

void add_ceiling_light(MeshBuilder& mesh, glm::vec3 min_corner, float size_x, float size_z) {
    // edge_u = +x, edge_v = +z: cross(edge_u, edge_v) points down (-y), into the room.
    mesh.quad(min_corner, glm::vec3(size_x, 0, 0), glm::vec3(0, 0, size_z));
}

}  // namespace bvhsim::scene::builtin
