// builtin_common.h: helpers shared by the built-in scene generators (not a public header).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "bvhsim/scene/random.h"
#include "bvhsim/scene/scene.h"
#include "mesh_builder.h"

namespace bvhsim::scene::builtin {

/// Appends a texture; returns its index.
int add_texture(Scene& scene, Texture texture);

/// Appends a material; returns its index.
std::uint32_t add_material(Scene& scene, std::string name, glm::vec3 base_color, float roughness,
                           float metallic = 0.0f, int texture = -1,
                           glm::vec3 emissive = glm::vec3(0.0f));

/// A camera at `position` looking at `target`, +Y up.
Camera look_at(glm::vec3 position, glm::vec3 target, float vertical_fov_degrees,
               float aspect = 16.0f / 9.0f);

/// Sets the scene's named views; the first becomes its camera.
void set_views(Scene& scene, std::vector<View> views, float aspect = 16.0f / 9.0f);

/// A plant: `leaves` thin curved leaves (u_steps x 2 quads each) around a stem from `base`.
void add_plant(MeshBuilder& mesh, SplitMix64& random, glm::vec3 base, float height, int leaves,
               int leaf_steps);

/// An emissive rectangle facing down (a ceiling light) at height y.
void add_ceiling_light(MeshBuilder& mesh, glm::vec3 min_corner, float size_x, float size_z);

}  // namespace bvhsim::scene::builtin
