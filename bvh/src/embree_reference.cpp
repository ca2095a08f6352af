// embree_reference.cpp: see embree_reference.h. Embree 3 API: rtcBuildBVH with user node
// callbacks (embree3/rtcore_builder.h), rtcNewScene / rtcCommitScene (rtcore_scene.h).
#include "bvhsim/bvh/embree_reference.h"

#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <embree3/rtcore.h>

#include "bvhsim/bvh/aabb.h"

namespace bvhsim::bvh {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

/// One node of the reference tree: inner (children and their boxes) or a leaf (its box).
struct ReferenceNode {
    bool leaf = false;
    unsigned count = 0;  ///< children, or primitives of a leaf
    ReferenceNode* children[4] = {};
    Aabb boxes[4];
    Aabb leaf_box;
};

void* create_node(RTCThreadLocalAllocator allocator, unsigned int, void*) {
    void* memory = rtcThreadLocalAlloc(allocator, sizeof(ReferenceNode), 16);
    return new (memory) ReferenceNode();
}

void set_children(void* node, void** children, unsigned int count, void*) {
    auto* inner = static_cast<ReferenceNode*>(node);
    inner->count = count;
    for (unsigned i = 0; i < count; ++i)
        inner->children[i] = static_cast<ReferenceNode*>(children[i]);
}

void set_bounds(void* node, const RTCBounds** bounds, unsigned int count, void*) {
    auto* inner = static_cast<ReferenceNode*>(node);
    for (unsigned i = 0; i < count; ++i) {
        inner->boxes[i].lo = glm::vec3(bounds[i]->lower_x, bounds[i]->lower_y, bounds[i]->lower_z);
        inner->boxes[i].hi = glm::vec3(bounds[i]->upper_x, bounds[i]->upper_y, bounds[i]->upper_z);
    }
}

void* create_leaf(RTCThreadLocalAllocator allocator, const RTCBuildPrimitive* primitives,
                  size_t count, void*) {
    void* memory = rtcThreadLocalAlloc(allocator, sizeof(ReferenceNode), 16);
    auto* leaf = new (memory) ReferenceNode();
    leaf->leaf = true;
    leaf->count = static_cast<unsigned>(count);
    for (size_t i = 0; i < count; ++i) {
        leaf->leaf_box.extend(
            glm::vec3(primitives[i].lower_x, primitives[i].lower_y, primitives[i].lower_z));
        leaf->leaf_box.extend(
            glm::vec3(primitives[i].upper_x, primitives[i].upper_y, primitives[i].upper_z));
    }
    return leaf;
}

void throw_on_error(RTCDevice device, const char* what) {
    const RTCError error = rtcGetDeviceError(device);
    if (error != RTC_ERROR_NONE)
        throw std::runtime_error(std::string("Embree: ") + what + " failed (error " +
                                 std::to_string(static_cast<int>(error)) + ")");
}

/// The same SAH formula as measure_bvh (bvh_statistics.h).
void price_tree(const ReferenceNode* root, const SahConstants& sah, EmbreeReport& report) {
    if (root->leaf) {  // one primitive: no box node at all
        report.builder_leaves = 1;
        report.builder_sah_cost = sah.triangle * root->count;
        return;
    }
    Aabb root_box;
    for (unsigned i = 0; i < root->count; ++i) root_box.extend(root->boxes[i]);
    const double inverse_root = 1.0 / root_box.half_area();
    double cost = 0.0;
    std::vector<const ReferenceNode*> stack = {root};
    while (!stack.empty()) {
        const ReferenceNode* node = stack.back();
        stack.pop_back();
        ++report.builder_inner_nodes;
        Aabb box;
        for (unsigned i = 0; i < node->count; ++i) box.extend(node->boxes[i]);
        cost += box.half_area() * inverse_root * sah.traversal;
        for (unsigned i = 0; i < node->count; ++i) {
            const ReferenceNode* child = node->children[i];
            if (!child->leaf) {
                stack.push_back(child);
                continue;
            }
            ++report.builder_leaves;
            cost += node->boxes[i].half_area() * inverse_root * sah.triangle * child->count;
        }
    }
    report.builder_sah_cost = cost;
}

std::vector<RTCBuildPrimitive> build_primitives(const scene::Scene& scene) {
    std::vector<RTCBuildPrimitive> primitives(scene.triangle_count());
    for (std::size_t t = 0; t < primitives.size(); ++t) {
        Aabb box;
        for (int corner = 0; corner < 3; ++corner) box.extend(scene.vertex(t, corner));
        primitives[t] = {box.lo.x, box.lo.y, box.lo.z, 0u,
                         box.hi.x, box.hi.y, box.hi.z, static_cast<unsigned>(t)};
    }
    return primitives;
}

void run_reference_builder(RTCDevice device, const scene::Scene& scene, const SahConstants& sah,
                           EmbreeReport& report) {
    std::vector<RTCBuildPrimitive> primitives = build_primitives(scene);
    RTCBVH bvh = rtcNewBVH(device);
    RTCBuildArguments arguments = rtcDefaultBuildArguments();
    arguments.buildQuality = RTC_BUILD_QUALITY_MEDIUM;
    arguments.maxBranchingFactor = 4;
    arguments.minLeafSize = 1;
    arguments.maxLeafSize = 1;
    arguments.traversalCost = static_cast<float>(sah.traversal);
    arguments.intersectionCost = static_cast<float>(sah.triangle);
    arguments.bvh = bvh;
    arguments.primitives = primitives.data();
    arguments.primitiveCount = primitives.size();
    arguments.primitiveArrayCapacity = primitives.size();
    arguments.createNode = create_node;
    arguments.setNodeChildren = set_children;
    arguments.setNodeBounds = set_bounds;
    arguments.createLeaf = create_leaf;
    const Clock::time_point start = Clock::now();
    void* root = rtcBuildBVH(&arguments);
    report.builder_seconds = seconds_since(start);
    throw_on_error(device, "rtcBuildBVH");
    if (root) price_tree(static_cast<const ReferenceNode*>(root), sah, report);
    rtcReleaseBVH(bvh);
}

void run_scene_build(RTCDevice device, const scene::Scene& scene, EmbreeReport& report) {
    const Clock::time_point start = Clock::now();
    RTCScene rtc_scene = rtcNewScene(device);
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    // Embree-owned buffers (rtcSetNewGeometryBuffer pads them for its SIMD loads).
    void* vertices = rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                             sizeof(glm::vec3), scene.positions.size());
    void* indices = rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                            sizeof(scene::TriangleIndices), scene.triangle_count());
    throw_on_error(device, "rtcSetNewGeometryBuffer");
    std::memcpy(vertices, scene.positions.data(), scene.positions.size() * sizeof(glm::vec3));
    std::memcpy(indices, scene.triangles.data(),
                scene.triangle_count() * sizeof(scene::TriangleIndices));
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(rtc_scene, geometry);
    rtcReleaseGeometry(geometry);
    const Clock::time_point commit = Clock::now();
    rtcCommitScene(rtc_scene);
    report.scene_commit_seconds = seconds_since(commit);
    report.scene_build_seconds = seconds_since(start);
    throw_on_error(device, "rtcCommitScene");
    rtcReleaseScene(rtc_scene);
}

}  // namespace

EmbreeReport run_embree_reference(const scene::Scene& scene, const EmbreeOptions& options,
                                  const SahConstants& sah) {
    const std::string config =
        options.threads > 0 ? "threads=" + std::to_string(options.threads) : "";
    RTCDevice device = rtcNewDevice(config.c_str());
    if (!device) throw std::runtime_error("Embree: rtcNewDevice failed");
    EmbreeReport report;
    try {
        if (options.scene_build) run_scene_build(device, scene, report);
        if (options.reference_builder) run_reference_builder(device, scene, sah, report);
    } catch (...) {
        rtcReleaseDevice(device);
        throw;
    }
    rtcReleaseDevice(device);
    return report;
}

}  // namespace bvhsim::bvh
