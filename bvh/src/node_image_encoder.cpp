// node_image_encoder.cpp: see node_image_encoder.h and bvh_image.h.
#include "node_image_encoder.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "bvh_layout.h"
#include "bvhsim/scene/fingerprint.h"

namespace bvhsim::bvh {

namespace {

constexpr std::uint32_t kQuietNaN = 0x7fc00000u;

/// Up to four binary nodes that become one box node's children, in BVH order.
struct WideChildren {
    BinaryNodeRef node[4];
    int count = 0;
};

WideChildren collapse(const BinaryBvh& bvh, const BinaryNodeRef& start) {
    WideChildren children;
    if (start.is_leaf()) {  // a one-triangle scene: the root box holds the triangle
        children.node[children.count++] = start;
        return children;
    }
    // Each child's area, once (a leaf's is -1: never opened).
    double areas[4];
    auto area_of = [&](const BinaryNodeRef& node) {
        return node.is_leaf() ? -1.0 : bvh.bounds(node).half_area();
    };
    children.node[0] = bvh.left(start);
    children.node[1] = bvh.right(start);
    areas[0] = area_of(children.node[0]);
    areas[1] = area_of(children.node[1]);
    children.count = 2;
    while (children.count < 4) {
        int widest = -1;
        double widest_area = -1.0;
        for (int i = 0; i < children.count; ++i) {
            if (areas[i] > widest_area) {
                widest = i;
                widest_area = areas[i];
            }
        }
        if (widest < 0) break;
        const BinaryNodeRef opened = children.node[widest];
        for (int i = children.count; i > widest + 1; --i) {
            children.node[i] = children.node[i - 1];
            areas[i] = areas[i - 1];
        }
        children.node[widest] = bvh.left(opened);
        children.node[widest + 1] = bvh.right(opened);
        areas[widest] = area_of(children.node[widest]);
        areas[widest + 1] = area_of(children.node[widest + 1]);
        ++children.count;
    }
    return children;
}

// Box nodes of the 4-wide subtree whose root box is binary node `root`.
std::size_t count_box_nodes(const BinaryBvh& bvh, const BinaryNodeRef& root) {
    std::size_t boxes = 0;
    std::vector<BinaryNodeRef> stack = {root};
    while (!stack.empty()) {
        const BinaryNodeRef node = stack.back();
        stack.pop_back();
        ++boxes;
        const WideChildren children = collapse(bvh, node);
        for (int i = 0; i < children.count; ++i)
            if (!children.node[i].is_leaf()) stack.push_back(children.node[i]);
    }
    return boxes;
}

// A box whose children are still to be laid out: its binary node, its own slot, its depth in
// the 4-wide tree (the root box is 0).
struct Pending {
    BinaryNodeRef binary_node;
    std::uint64_t offset;
    int depth;
};

// A subtree laid out on its own: its root box, and where its descendants' bytes start.
struct Subtree {
    Pending root;
    std::uint64_t region;
};

// Boxes at kSubtreeDepth are laid out in parallel, each with its own region: up to 4^4 = 256
// subtrees, enough for threads to even out subtrees of different sizes.
constexpr int kSubtreeDepth = 4;

// Runs task(i) for i < count on `threads` threads, tasks handed out in order.
template <typename Task>
void run_tasks(std::size_t count, int threads, const Task& task) {
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t i; (i = next.fetch_add(1)) < count;) task(i);
    };
    std::vector<std::thread> helpers;
    const int helpers_wanted = std::min<int>(threads, static_cast<int>(count)) - 1;
    for (int t = 0; t < helpers_wanted; ++t) helpers.emplace_back(worker);
    worker();
    for (std::thread& helper : helpers) helper.join();
}

class Encoder {
  public:
    Encoder(const BinaryBvh& bvh, const scene::Scene& scene, BvhImage& image, int threads)
        : m_bvh(bvh), m_scene(scene), m_image(image), m_threads(threads) {}
    void run();

  private:
    void lay_out(const Pending& root, std::uint64_t end, std::vector<Subtree>* cut);
    void write_box(std::uint64_t offset, const BinaryNodeRef& binary_node,
                   const WideChildren& children, const std::uint32_t pointers[4],
                   const Aabb bounds[4]);
    Aabb write_triangle(std::uint64_t offset, std::uint32_t bvh_index);

    const BinaryBvh& m_bvh;
    const scene::Scene& m_scene;
    BvhImage& m_image;
    int m_threads;
    std::vector<std::uint32_t> m_emissive_prefix;  ///< emissive triangles before BVH index i
    std::vector<BinaryNodeRef> m_cut_boxes;        ///< the boxes at kSubtreeDepth, in walk order
    std::vector<std::uint64_t> m_cut_bytes;        ///< the bytes below each of them
};

// The layout is one depth-first walk from the root: a popped box's children get consecutive
// slots at the end, then child 0's subtree is laid out, then child 1's, ... So the boxes at
// kSubtreeDepth own contiguous regions whose sizes follow from their subtrees alone
// (128 B per box below them, 64 B per triangle): the walk stops at them, reserves their
// regions, and they are laid out in parallel, to the same bytes.
void Encoder::run() {
    const std::size_t n = m_image.triangle_order.size();
    if (m_bvh.nodes.size() + 1 != n)
        throw std::invalid_argument("node image encoder: a binary BVH over another triangle count");
    m_emissive_prefix.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
        m_emissive_prefix[i + 1] = m_emissive_prefix[i] + m_image.emissive[i];
    std::size_t top_boxes = 0;  // boxes above kSubtreeDepth
    std::vector<std::pair<BinaryNodeRef, int>> stack = {{m_bvh.root(), 0}};
    while (!stack.empty()) {
        const auto [node, depth] = stack.back();
        stack.pop_back();
        if (depth == kSubtreeDepth) {
            m_cut_boxes.push_back(node);
            continue;
        }
        ++top_boxes;
        const WideChildren children = collapse(m_bvh, node);
        for (int i = children.count - 1; i >= 0; --i)
            if (!children.node[i].is_leaf()) stack.push_back({children.node[i], depth + 1});
    }
    std::vector<std::size_t> cut_boxes(m_cut_boxes.size());
    run_tasks(m_cut_boxes.size(), m_threads,
              [&](std::size_t i) { cut_boxes[i] = count_box_nodes(m_bvh, m_cut_boxes[i]); });
    std::size_t boxes = top_boxes;
    for (std::size_t i = 0; i < m_cut_boxes.size(); ++i) {
        boxes += cut_boxes[i];
        m_cut_bytes.push_back((cut_boxes[i] - 1) * 128ull + m_cut_boxes[i].count * 64ull);
    }
    const std::uint64_t bytes = boxes * 128ull + n * 64ull;
    if (bytes > (1ull << 35)) throw std::length_error("node memory over 32 GiB: not addressable");
    // Not zero-filled: box nodes (128 B) and triangle nodes (64 B) tile the image exactly and
    // lay_out writes each one whole, on the thread that lays out its subtree (which so also
    // takes its page faults).
    m_image.words.resize(bytes / 4);
    std::vector<Subtree> subtrees;
    lay_out({m_bvh.root(), 0, 0}, 128, &subtrees);
    run_tasks(subtrees.size(), m_threads,
              [&](std::size_t i) { lay_out(subtrees[i].root, subtrees[i].region, nullptr); });
}

// Lays out the boxes below `root` (its own slot already allocated), allocating from `end`.
// With `cut`, a box at kSubtreeDepth is not entered: its region is reserved and it is added
// to `cut` (the boxes come in the order of m_cut_boxes, the same walk).
void Encoder::lay_out(const Pending& root, std::uint64_t end, std::vector<Subtree>* cut) {
    std::vector<Pending> stack = {root};
    while (!stack.empty()) {
        const Pending box = stack.back();
        stack.pop_back();
        if (cut && box.depth == kSubtreeDepth) {
            const std::size_t index = cut->size();
            if (index >= m_cut_boxes.size() || m_cut_boxes[index].first != box.binary_node.first)
                throw std::logic_error("node image encoder: subtrees out of walk order");
            cut->push_back({box, end});
            end += m_cut_bytes[index];
            continue;
        }
        const WideChildren children = collapse(m_bvh, box.binary_node);
        std::uint32_t pointers[4];
        std::uint64_t offsets[4];
        Aabb bounds[4];
        for (int i = 0; i < children.count; ++i) {
            const BinaryNodeRef& child = children.node[i];
            offsets[i] = end;
            end += child.is_leaf() ? 64 : 128;
            pointers[i] = bvh_make_node_pointer(
                offsets[i], child.is_leaf() ? BVH_NODE_TRIANGLE_0 : BVH_NODE_BOX32);
            // A leaf's box is its triangle's: the one the builder split it off with.
            bounds[i] =
                child.is_leaf() ? write_triangle(offsets[i], child.first) : m_bvh.bounds(child);
        }
        write_box(box.offset, box.binary_node, children, pointers, bounds);
        for (int i = children.count - 1; i >= 0; --i)  // child 0's subtree is laid out first
            if (!children.node[i].is_leaf())
                stack.push_back({children.node[i], offsets[i], box.depth + 1});
    }
}

void Encoder::write_box(std::uint64_t offset, const BinaryNodeRef& binary_node,
                        const WideChildren& children, const std::uint32_t pointers[4],
                        const Aabb bounds[4]) {
    BvhBox32Node box;
    std::uint32_t mask = 0;
    for (int i = 0; i < 4; ++i) {
        if (i >= children.count) {
            box.child[i] = BVH_INVALID_NODE;
            for (int k = 0; k < 6; ++k) std::memcpy(&box.bounds[i][k], &kQuietNaN, 4);
            continue;
        }
        const BinaryNodeRef& child = children.node[i];
        box.child[i] = pointers[i];
        for (int k = 0; k < 3; ++k) {
            box.bounds[i][k] = bounds[i].lo[k];
            box.bounds[i][3 + k] = bounds[i].hi[k];
        }
        if (m_emissive_prefix[child.first + child.count] != m_emissive_prefix[child.first])
            mask |= 1u << i;
    }
    box.first_triangle = binary_node.first;
    box.triangle_count = binary_node.count;
    box.emissive_mask = mask;
    box.reserved = 0;
    std::memcpy(&m_image.words[offset / 4], &box, sizeof box);
}

// Writes triangle node `bvh_index` and returns its box (triangle_box, as the builder took it).
Aabb Encoder::write_triangle(std::uint64_t offset, std::uint32_t bvh_index) {
    BvhTriangleNode triangle;
    std::memset(&triangle, 0, sizeof triangle);
    const std::uint32_t original = m_image.triangle_order[bvh_index];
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
    return triangle_box(m_scene, original);
}

// The image of `bvh` whose BVH order is `triangle_order` (the binary's own, copied or moved).
BvhImage encode(const BinaryBvh& bvh, std::vector<std::uint32_t> triangle_order,
                const scene::Scene& scene, int threads) {
    if (threads <= 0) threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    BvhImage image;
    image.triangle_order = std::move(triangle_order);
    const std::size_t n = image.triangle_order.size();
    image.emissive.resize(n);
    image.materials.resize(n);
    const std::size_t chunks = n < (1u << 16) ? 1 : static_cast<std::size_t>(threads);
    run_tasks(chunks, threads, [&](std::size_t chunk) {
        for (std::size_t i = n * chunk / chunks; i < n * (chunk + 1) / chunks; ++i) {
            const std::uint32_t original = image.triangle_order[i];
            image.materials[i] = scene.triangle_materials[original];
            image.emissive[i] = scene.triangle_is_emissive(original) ? 1 : 0;
        }
    });
    Encoder(bvh, scene, image, threads).run();
    return image;
}

}  // namespace

BvhImage encode_node_image(const BinaryBvh& bvh, const scene::Scene& scene, int threads) {
    return encode(bvh, bvh.triangle_order, scene, threads);
}

BvhImage encode_node_image(BinaryBvh&& bvh, const scene::Scene& scene, int threads) {
    std::vector<std::uint32_t> order = std::move(bvh.triangle_order);
    return encode(bvh, std::move(order), scene, threads);
}

std::uint64_t image_fingerprint(std::span<const std::uint32_t> words) {
    return scene::fingerprint_of(words);
}

}  // namespace bvhsim::bvh
