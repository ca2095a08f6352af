// gltf_internal.h: the pieces of the glTF loader, one file each (not a public header).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "bvhsim/scene/scene.h"

namespace tinygltf {
class Model;
struct Material;
struct Primitive;
}  // namespace tinygltf

namespace bvhsim::scene::gltf {

using Warn = std::function<void(const std::string&)>;

/// A node of the chosen scene with its world transform (spec §3.5.2: parent * local).
struct NodeInstance {
    int node = -1;
    glm::dmat4 world{1.0};
};

/// The scene's nodes in depth-first order. Throws on a missing scene, a node index out of
/// range, a cycle ("recursive node graph") or a node with two parents (spec §3.5.1: the node
/// hierarchy must be a set of disjoint strict trees).
std::vector<NodeInstance> flatten_scene_nodes(const tinygltf::Model& model);

/// The node's local transform: its matrix, or T * R * S (spec §3.5.2).
glm::dmat4 local_transform(const tinygltf::Model& model, int node);

/// Materials and textures (Scene::materials[i] = glTF material i; one extra default material
/// at the end for primitives without one). Returns the default material's index. A texture
/// whose image was not decoded (missing, or unreadable: `image_problem` says why the first
/// was) leaves its material with its factor; one warning counts them all.
std::uint32_t convert_materials(const tinygltf::Model& model, Scene& scene,
                                const std::string& image_problem, const Warn& warn);

/// Appends one primitive, transformed to world space. Skips (with a warning) primitives whose
/// mode is not TRIANGLES or that have no POSITION; throws on malformed data.
void append_primitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                      const glm::dmat4& world, std::uint32_t default_material, Scene& scene,
                      const std::string& where, const Warn& warn);

/// Every usable perspective camera placed by a node, in node order, posed by its node
/// (unusable ones are skipped with a warning).
std::vector<Camera> find_cameras(const tinygltf::Model& model,
                                 const std::vector<NodeInstance>& nodes, const Warn& warn);

/// Every KHR_lights_punctual light placed by a node, in node order, in world space. Throws on
/// malformed light data (a bad type, colour, intensity, range or cone, a node naming a light
/// that does not exist); a light node with a degenerate transform is skipped with a warning.
std::vector<PunctualLight> find_lights(const tinygltf::Model& model,
                                       const std::vector<NodeInstance>& nodes, const Warn& warn);

/// The material's KHR_materials_emissive_strength multiplier (1 without the extension);
/// throws when it is not a finite number >= 0. `where` names the material in the message.
float emissive_strength(const tinygltf::Material& material, const std::string& where);

}  // namespace bvhsim::scene::gltf
