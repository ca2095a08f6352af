// procedural_textures.h: textures generated in code for the built-in scenes, so that material
// and texture blending at LOD proxies (docs/traversal.md §2-3) has something to show.
#pragma once

#include <glm/glm.hpp>

#include "bvhsim/scene/texture.h"

namespace bvhsim::scene {

/// Two-colour checkerboard, `squares` per side.
Texture checker_texture(int size, int squares, glm::vec3 color_a, glm::vec3 color_b);
/// Wood: growth rings along u, perturbed by value noise, with plank seams.
Texture wood_texture(int size, glm::vec3 light, glm::vec3 dark, int planks);
/// Bricks in running bond with mortar lines.
Texture brick_texture(int size, glm::vec3 brick, glm::vec3 mortar);
/// A leaf: green gradient with a central vein and side veins.
Texture leaf_texture(int size);
/// Building facade: a grid of windows (dark glass) on a wall colour.
Texture facade_texture(int size, int columns, int rows, glm::vec3 wall, glm::vec3 window);

}  // namespace bvhsim::scene
