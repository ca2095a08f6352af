// node_image_encoder.cpp: see node_image_encoder.h and bvh_image.h.
#include "node_image_encoder.h"

#include <cstring>
#include <stdexcept>

#include "bvh_layout.h"
#include "bvhsim/scene/fingerprint.h"

namespace bvhsim::bvh {

namespace {

constexpr std::uint32_t kQuietNaN = 0x7fc00000u;

/// Up to four binary nodes that become one box node's children, in BVH order.
struct WideChildren {
    std::uint32_t node[4];
    int count = 0;
};

WideChildren collapse(const BinaryBvh& bvh, std::uint32_t binary_node) {
    WideChildren children;
    const BinaryNode& start = bvh.nodes[binary_node];
    if (start.is_leaf()) {  // a one-triangle scene: the root box holds the triangle
        children.node[children.count++] = binary_node;
        return children;
    }
    children.node[0] = start.left_child;
    children.node[1] = start.left_child + 1;
    children.count = 2;
    while (children.count < 4) {
        int widest = -1;
        double widest_area = -1.0;
        for (int i = 0; i < children.count; ++i) {
            const BinaryNode& child = bvh.nodes[children.node[i]];
            if (!child.is_leaf() && child.bounds.half_area() > widest_area) {
                widest = i;
                widest_area = child.bounds.half_area();
            }
        }
        if (widest < 0) break;
        const std::uint32_t left = bvh.nodes[children.node[widest]].left_child;
        for (int i = children.count; i > widest + 1; --i) children.node[i] = children.node[i - 1];
        children.node[widest] = left;
        children.node[widest + 1] = left + 1;
        ++children.count;
    }
    return children;
}

std::size_t count_box_nodes(const BinaryBvh& bvh) {
    std::size_t boxes = 0;
    std::vector<std::uint32_t> stack = {0};
    while (!stack.empty()) {
        const std::uint32_t node = stack.back();
        stack.pop_back();
        ++boxes;
        const WideChildren children = collapse(bvh, node);
        for (int i = 0; i < children.count; ++i)
            if (!bvh.nodes[children.node[i]].is_leaf()) stack.push_back(children.node[i]);
    }
    return boxes;
}

class Encoder {
  public:
    Encoder(const BinaryBvh& bvh, const scene::Scene& scene, BvhImage& image)
        : m_bvh(bvh), m_scene(scene), m_image(image) {}
    void run();

  private:
    std::uint64_t allocate(std::uint64_t bytes);
    void write_box(std::uint64_t offset, std::uint32_t binary_node, const WideChildren& children,
                   const std::uint32_t pointers[4]);
    void write_triangle(std::uint64_t offset, std::uint32_t bvh_index);

    const BinaryBvh& m_bvh;
    const scene::Scene& m_scene;
    BvhImage& m_image;
    std::vector<std::uint32_t> m_emissive_prefix;  ///< emissive triangles before BVH index i
    std::uint64_t m_end = 0;
};

std::uint64_t Encoder::allocate(std::uint64_t bytes) {
    const std::uint64_t offset = m_end;
    m_end += bytes;
    return offset;
}

void Encoder::run() {
    const std::size_t n = m_bvh.triangle_order.size();
    m_emissive_prefix.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
        m_emissive_prefix[i + 1] = m_emissive_prefix[i] + m_image.emissive[i];
    const std::uint64_t bytes = count_box_nodes(m_bvh) * 128ull + n * 64ull;
    if (bytes > (1ull << 35)) throw std::length_error("node memory over 32 GiB: not addressable");
    m_image.words.assign(bytes / 4, 0u);

    struct Pending {
        std::uint32_t binary_node;
        std::uint64_t offset;
    };
    std::vector<Pending> stack = {{0, allocate(128)}};
    while (!stack.empty()) {
        const Pending box = stack.back();
        stack.pop_back();
        const WideChildren children = collapse(m_bvh, box.binary_node);
        std::uint32_t pointers[4];
        std::uint64_t offsets[4];
        for (int i = 0; i < children.count; ++i) {
            const BinaryNode& child = m_bvh.nodes[children.node[i]];
            offsets[i] = allocate(child.is_leaf() ? 64 : 128);
            pointers[i] = bvh_make_node_pointer(
                offsets[i], child.is_leaf() ? BVH_NODE_TRIANGLE_0 : BVH_NODE_BOX32);
            if (child.is_leaf()) write_triangle(offsets[i], child.first);
        }
        write_box(box.offset, box.binary_node, children, pointers);
        for (int i = children.count - 1; i >= 0; --i)  // child 0's subtree is laid out first
            if (!m_bvh.nodes[children.node[i]].is_leaf())
                stack.push_back({children.node[i], offsets[i]});
    }
}

void Encoder::write_box(std::uint64_t offset, std::uint32_t binary_node,
                        const WideChildren& children, const std::uint32_t pointers[4]) {
    BvhBox32Node box;
    std::uint32_t mask = 0;
    for (int i = 0; i < 4; ++i) {
        if (i >= children.count) {
            box.child[i] = BVH_INVALID_NODE;
            for (int k = 0; k < 6; ++k) std::memcpy(&box.bounds[i][k], &kQuietNaN, 4);
            continue;
        }
        const BinaryNode& child = m_bvh.nodes[children.node[i]];
        box.child[i] = pointers[i];
        for (int k = 0; k < 3; ++k) {
            box.bounds[i][k] = child.bounds.lo[k];
            box.bounds[i][3 + k] = child.bounds.hi[k];
        }
        if (m_emissive_prefix[child.first + child.count] != m_emissive_prefix[child.first])
            mask |= 1u << i;
    }
    const BinaryNode& node = m_bvh.nodes[binary_node];
    box.first_triangle = node.first;
    box.triangle_count = node.count;
    box.emissive_mask = mask;
    box.reserved = 0;
    std::memcpy(&m_image.words[offset / 4], &box, sizeof box);
}

void Encoder::write_triangle(std::uint64_t offset, std::uint32_t bvh_index) {
    BvhTriangleNode triangle;
    std::memset(&triangle, 0, sizeof triangle);
    const std::uint32_t original = m_bvh.triangle_order[bvh_index];
    for (int corner = 0; corner < 3; ++corner) {
        const glm::vec3 p = m_scene.vertex(original, corner);
        triangle.v[corner][0] = p.x;
        triangle.v[corner][1] = p.y;
        triangle.v[corner][2] = p.z;
    }
    triangle.triangle_id = BVH_TRIANGLE_ID_IDENTITY;
    std::uint32_t* words = &m_image.words[offset / 4];
    std::memcpy(words, &triangle, sizeof triangle);
    words[BVH_TRIANGLE_PRIMITIVE_WORD] = bvh_index;  // byte 48, the V4 slot type 0 never reads
}

}  // namespace

BvhImage encode_node_image(const BinaryBvh& bvh, const scene::Scene& scene) {
    BvhImage image;
    image.triangle_order = bvh.triangle_order;
    const std::size_t n = bvh.triangle_order.size();
    image.emissive.resize(n);
    image.materials.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t original = bvh.triangle_order[i];
        image.materials[i] = scene.triangle_materials[original];
        image.emissive[i] = scene.triangle_is_emissive(original) ? 1 : 0;
    }
    Encoder(bvh, scene, image).run();
    return image;
}

std::uint64_t image_fingerprint(std::span<const std::uint32_t> words) {
    return scene::fingerprint_of(words);
}

}  // namespace bvhsim::bvh
