// builtin_foliage.h: porous vegetation for the built-in scenes (not a public header): trees
// with a canopy of many small leaves and ivy on walls, the dense, porous geometry of the
// AMD LOD paper's test scenes (Bistro, San Miguel: its §5) where a cone-traced ray ends on
// a leaf after a deep descent.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "bvhsim/scene/random.h"
#include "mesh_builder.h"

namespace bvhsim::scene::builtin {

struct TreeShape {
    float trunk_height = 3.0f;
    float trunk_radius = 0.18f;
    glm::vec3 canopy_radii{2.8f, 2.0f, 2.8f};  ///< the canopy ellipsoid's half-axes
    int leaves = 20000;
    float leaf_length = 0.16f;  ///< mean; each leaf varies by +-30 %
    int branches = 6;
};

/// A tree standing on `base`: trunk and branches in `bark`, a canopy of `shape.leaves` bent
/// leaves (4 triangles each) filling an ellipsoid above the trunk, in `leaf`.
void add_tree(MeshBuilder& mesh, SplitMix64& random, glm::vec3 base, const TreeShape& shape,
              std::uint32_t bark, std::uint32_t leaf);

/// Ivy on a wall: `leaves` leaves (2 triangles each) in a layer up to `depth` in front of the
/// rectangle corner + s * edge_u + t * edge_v (s, t in [0, 1]) on the side `facing` points
/// to, denser near the ground.
void add_ivy(MeshBuilder& mesh, SplitMix64& random, glm::vec3 corner, glm::vec3 edge_u,
             glm::vec3 edge_v, glm::vec3 facing, int leaves, float depth);

}  // namespace bvhsim::scene::builtin
