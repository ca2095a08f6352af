// gltf_nodes.cpp: the node hierarchy of a glTF scene, flattened with world transforms.
#include <stdexcept>
#include <string>

#include <tiny_gltf.h>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gltf_internal.h"

namespace bvhsim::scene::gltf {

namespace {

int chosen_scene(const tinygltf::Model& model) {
    if (model.scenes.empty()) throw std::runtime_error("the file defines no scene");
    if (model.defaultScene < 0) return 0;  // spec §3.4: any scene may be shown then
    if (static_cast<std::size_t>(model.defaultScene) >= model.scenes.size())
        throw std::runtime_error("default scene " + std::to_string(model.defaultScene) +
                                 " does not exist");
    return model.defaultScene;
}

void check_node_index(const tinygltf::Model& model, int node) {
    if (node < 0 || static_cast<std::size_t>(node) >= model.nodes.size())
        throw std::runtime_error("node index " + std::to_string(node) + " out of range (" +
                                 std::to_string(model.nodes.size()) + " nodes)");
}

bool all_finite(const glm::dmat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

}  // namespace

glm::dmat4 local_transform(const tinygltf::Model& model, int node_index) {
    const tinygltf::Node& node = model.nodes[node_index];
    if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());  // column-major
    if (!node.matrix.empty())
        throw std::runtime_error("node " + std::to_string(node_index) + " has a matrix of " +
                                 std::to_string(node.matrix.size()) + " numbers");
    glm::dmat4 transform(1.0);
    if (node.translation.size() == 3)
        transform[3] = glm::dvec4(node.translation[0], node.translation[1], node.translation[2], 1);
    if (node.rotation.size() == 4) {
        // glTF quaternions are (x, y, z, w); glm's constructor takes (w, x, y, z).
        const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
        transform = transform * glm::mat4_cast(glm::normalize(q));
    }
    if (node.scale.size() == 3)
        transform =
            transform * glm::dmat4(glm::dvec4(node.scale[0], 0, 0, 0),
                                   glm::dvec4(0, node.scale[1], 0, 0),
                                   glm::dvec4(0, 0, node.scale[2], 0), glm::dvec4(0, 0, 0, 1));
    return transform;
}

std::vector<NodeInstance> flatten_scene_nodes(const tinygltf::Model& model) {
    const tinygltf::Scene& scene = model.scenes[chosen_scene(model)];
    // 0 unvisited, 1 on the current path, 2 done: a node met while on the path is a cycle.
    std::vector<unsigned char> state(model.nodes.size(), 0);
    std::vector<NodeInstance> order;
    struct Frame {
        int node;
        std::size_t next_child;
        glm::dmat4 world;
    };
    std::vector<Frame> path;
    auto enter = [&](int node, const glm::dmat4& parent) {
        check_node_index(model, node);
        if (state[node] == 1)
            throw std::runtime_error("recursive node graph: node " + std::to_string(node) +
                                     " is its own ancestor");
        if (state[node] == 2)
            throw std::runtime_error("node " + std::to_string(node) + " has more than one parent");
        state[node] = 1;
        const glm::dmat4 world = parent * local_transform(model, node);
        if (!all_finite(world))
            throw std::runtime_error("node " + std::to_string(node) +
                                     " has a non-finite transform");
        order.push_back({node, world});
        path.push_back({node, 0, world});
    };
    for (int root : scene.nodes) {
        enter(root, glm::dmat4(1.0));
        while (!path.empty()) {
            Frame& top = path.back();
            const std::vector<int>& children = model.nodes[top.node].children;
            if (top.next_child == children.size()) {
                state[top.node] = 2;
                path.pop_back();
                continue;
            }
            const int child = children[top.next_child++];
            const glm::dmat4 world = top.world;  // enter() may reallocate `path`
            enter(child, world);
        }
    }
    return order;
}

std::vector<Camera> find_cameras(const tinygltf::Model& model,
                                 const std::vector<NodeInstance>& nodes, const Warn& warn) {
    std::vector<Camera> cameras;
    for (const NodeInstance& instance : nodes) {
        const int index = model.nodes[instance.node].camera;
        if (index < 0) continue;
        if (static_cast<std::size_t>(index) >= model.cameras.size())
            throw std::runtime_error("node " + std::to_string(instance.node) +
                                     " refers to camera " + std::to_string(index) +
                                     " which does not exist");
        const tinygltf::Camera& source = model.cameras[index];
        const double yfov = source.perspective.yfov;
        if (source.type != "perspective" || !(yfov > 0.0 && yfov < 3.1)) {
            warn("camera " + std::to_string(index) +
                 " is not a usable perspective camera; skipped");
            continue;
        }
        // Spec §3.10.1: the camera looks down its node's local -Z, +Y up.
        const glm::dmat3 rotation(instance.world);
        const glm::dvec3 look = glm::normalize(rotation * glm::dvec3(0, 0, -1));
        const glm::dvec3 up_hint = rotation * glm::dvec3(0, 1, 0);
        const glm::dvec3 up = glm::normalize(up_hint - look * glm::dot(up_hint, look));
        if (!std::isfinite(look.x + look.y + look.z + up.x + up.y + up.z)) {
            warn("camera node " + std::to_string(instance.node) + " has a degenerate transform");
            continue;
        }
        Camera camera;
        camera.position = glm::vec3(instance.world[3]);
        camera.look_direction = glm::vec3(look);
        camera.up = glm::vec3(up);
        camera.vertical_fov_degrees = static_cast<float>(glm::degrees(yfov));
        const double aspect = source.perspective.aspectRatio;
        camera.aspect =
            aspect > 0.0 && std::isfinite(aspect) ? static_cast<float>(aspect) : 16.0f / 9.0f;
        cameras.push_back(camera);
    }
    return cameras;
}

}  // namespace bvhsim::scene::gltf
