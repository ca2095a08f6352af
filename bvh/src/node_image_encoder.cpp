// node_image_encoder.cpp: see node_image_encoder.h and bvh_image.h.
#include "node_image_encoder.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "bvh_layout.h"
#include "bvhsim/scene/fingerprint.h"
#include "node_writers.h"
#include "pair_nodes.h"
#include "wide_collapse.h"

namespace bvhsim::bvh {

namespace {

// A box whose children are still to be laid out: its plan, its own slot, its depth in the
// 4-wide tree (the root box is 0).
struct Pending {
    BinaryNodeRef binary_node;
    BoxPlan plan;
    std::uint64_t offset;
    int depth;
};

// A subtree laid out on its own: its root box, and where its descendants' bytes start.
struct Subtree {
    Pending root;
    std::uint64_t region;
};

// The dense collapse's area term, in bytes per scene triangle per unit of area relative to
// the root's: of the weights measured (docs/bvh_formats.md "Dense collapse"), the one whose
// SAH cost stays below the widest collapse's on every study scene, within 1.3 % of the bytes
// of the byte-only optimum.
constexpr double kDenseAreaBytes = 0.64;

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

// Node bytes a range-record table needs: 8 B per 64 B node slot, in whole 64 B slots
// (docs/bvh_formats.md, "Range records").
std::uint64_t range_table_bytes(std::uint64_t node_bytes) {
    const std::uint64_t bytes = node_bytes / 64 * 8;
    return (bytes + 63) / 64 * 64;
}

class Encoder {
  public:
    Encoder(const BinaryBvh& bvh, const scene::Scene& scene, BvhImage& image, int threads)
        : m_bvh(bvh), m_image(image), m_threads(threads) {
        m_in.bvh = &bvh;
        m_in.scene = &scene;
        m_in.format = image.format;
    }
    void run();

  private:
    BoxPlan plan(const BinaryNodeRef& box_node, bool is_root, bool sizes_only = false) const;
    std::uint64_t subtree_bytes(const BoxPlan& root_plan) const;
    void lay_out(const Pending& root, std::uint64_t end, std::vector<Subtree>* cut);
    std::uint64_t allocate_children(const Pending& box, std::uint64_t end,
                                    std::uint32_t pointers[4], Pending children[4]);
    void write_box(const Pending& box, const std::uint32_t pointers[4]);

    const BinaryBvh& m_bvh;
    BvhImage& m_image;
    int m_threads;
    PlanInputs m_in;
    PairNodes m_pairs;                     ///< the inner nodes a box takes whole as a pair
    std::optional<DenseCollapse> m_dense;  ///< set when the format asks for the dense collapse
    std::vector<std::uint32_t> m_emissive_prefix;  ///< emissive triangles before BVH index i
    std::vector<Pending> m_cut_boxes;              ///< the boxes at kSubtreeDepth, in walk order
    std::vector<std::uint64_t> m_cut_bytes;        ///< the bytes below each of them
};

BoxPlan Encoder::plan(const BinaryNodeRef& box_node, bool is_root, bool sizes_only) const {
    const WideChildren children =
        m_dense ? m_dense->children(box_node) : collapse_widest(m_bvh, m_pairs, box_node);
    BoxPlan plan;
    plan.count = children.count;
    for (int i = 0; i < children.count; ++i) plan.node[i] = children.node[i];
    plan_box(m_in, m_pairs, box_node, is_root, plan, sizes_only);
    return plan;
}

// Bytes of the 4-wide subtree whose root box is planned as `root_plan`, its own included (the
// plans below it only sized: lay_out plans them again, whole).
std::uint64_t Encoder::subtree_bytes(const BoxPlan& root_plan) const {
    std::uint64_t bytes = 0;
    std::vector<BoxPlan> stack = {root_plan};
    while (!stack.empty()) {
        const BoxPlan box = stack.back();
        stack.pop_back();
        bytes += box.own_bytes() + box.triangle_bytes();
        for (int i = 0; i < box.count; ++i)
            if (box.is_box(i)) stack.push_back(plan(box.node[i], false, true));
    }
    return bytes;
}

// The layout is one depth-first walk from the root: a popped box's children get consecutive
// slots at the end, then child 0's subtree is laid out, then child 1's, ... So the boxes at
// kSubtreeDepth own contiguous regions whose sizes follow from their subtrees alone (each
// box's and triangle node's size follows from its plan): the walk stops at them, reserves
// their regions, and they are laid out in parallel, to the same bytes.
void Encoder::run() {
    const std::size_t n = m_image.triangle_order.size();
    if (m_bvh.nodes.size() + 1 != n)
        throw std::invalid_argument("node image encoder: a binary BVH over another triangle count");
    m_emissive_prefix.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
        m_emissive_prefix[i + 1] = m_emissive_prefix[i] + m_image.emissive[i];
    m_in.triangle_order = m_image.triangle_order;
    m_in.emissive_prefix = m_emissive_prefix;
    m_pairs = PairNodes(m_in);
    if (m_image.format.collapse == WideCollapse::kDense && !m_bvh.nodes.empty()) {
        // A box node's cost: its bytes plus kDenseAreaBytes per triangle of the scene times
        // its area over the root's (the share of rays that would visit it), so the collapse
        // saves bytes without giving up SAH cost (docs/bvh_formats.md "Dense collapse").
        const double root_area = m_bvh.bounds(m_bvh.root()).half_area();
        const double area_bytes =
            kDenseAreaBytes * static_cast<double>(n) / (root_area > 0.0 ? root_area : 1.0);
        const std::uint32_t root_index = m_bvh.root().index;
        m_dense.emplace(m_bvh, m_pairs, [&](const BinaryNodeRef& node) {
            return static_cast<double>(estimated_box_bytes(m_in, node, node.index == root_index)) +
                   area_bytes * m_bvh.bounds(node).half_area();
        });
    }
    std::uint64_t top_bytes = 0;  // boxes above kSubtreeDepth and their triangle nodes
    const Pending root{m_bvh.root(), plan(m_bvh.root(), true), 0, 0};
    std::vector<Pending> stack = {root};
    while (!stack.empty()) {
        const Pending box = stack.back();
        stack.pop_back();
        if (box.depth == kSubtreeDepth) {
            m_cut_boxes.push_back(box);
            continue;
        }
        top_bytes += box.plan.own_bytes() + box.plan.triangle_bytes();
        for (int i = box.plan.count - 1; i >= 0; --i)
            if (box.plan.is_box(i))
                stack.push_back(
                    {box.plan.node[i], plan(box.plan.node[i], false, true), 0, box.depth + 1});
    }
    std::vector<std::uint64_t> cut_bytes(m_cut_boxes.size());
    run_tasks(m_cut_boxes.size(), m_threads,
              [&](std::size_t i) { cut_bytes[i] = subtree_bytes(m_cut_boxes[i].plan); });
    std::uint64_t node_bytes = top_bytes;
    for (std::size_t i = 0; i < m_cut_boxes.size(); ++i) {
        node_bytes += cut_bytes[i];
        m_cut_bytes.push_back(cut_bytes[i] - m_cut_boxes[i].plan.own_bytes());
    }
    const bool ranges = m_image.format.box16 != Box16Mode::kNone;
    const std::uint64_t bytes = node_bytes + (ranges ? range_table_bytes(node_bytes) : 0);
    if (bytes > (1ull << 35)) throw std::length_error("node memory over 32 GiB: not addressable");
    // Not zero-filled: the nodes tile the image exactly and lay_out writes each one whole, on
    // the thread that lays out its subtree (which so also takes its page faults). The range
    // records are zeroed here; lay_out fills those of box16 nodes.
    m_image.words.resize(bytes / 4);
    if (ranges) {
        m_image.range_table_offset = node_bytes;
        std::fill(m_image.words.begin() + static_cast<std::ptrdiff_t>(node_bytes / 4),
                  m_image.words.end(), 0u);
    }
    std::vector<Subtree> subtrees;
    lay_out(root, root.plan.own_bytes(), &subtrees);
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
            if (index >= m_cut_boxes.size() ||
                m_cut_boxes[index].binary_node.first != box.binary_node.first)
                throw std::logic_error("node image encoder: subtrees out of walk order");
            cut->push_back({box, end});
            end += m_cut_bytes[index];
            continue;
        }
        std::uint32_t pointers[4];
        Pending children[4];
        end = allocate_children(box, end, pointers, children);
        write_box(box, pointers);
        for (int i = box.plan.count - 1; i >= 0; --i)  // child 0's subtree is laid out first
            if (box.plan.is_box(i)) stack.push_back(children[i]);
    }
}

// Gives each child of `box` its slot from `end` in child order, writes the triangle nodes and
// plans the box children; returns the new end.
std::uint64_t Encoder::allocate_children(const Pending& box, std::uint64_t end,
                                         std::uint32_t pointers[4], Pending children[4]) {
    const BoxPlan& p = box.plan;
    for (int i = 0; i < p.count; ++i) {
        const BinaryNodeRef& child = p.node[i];
        if (p.is_box(i)) {
            children[i] = {child, plan(child, false), end, box.depth + 1};
            pointers[i] = bvh_make_node_pointer(
                end, children[i].plan.box16 ? BVH_NODE_BOX16 : BVH_NODE_BOX32);
            end += children[i].plan.own_bytes();
            continue;
        }
        std::uint32_t* words = &m_image.words[end / 4];
        if (p.kind[i] == ChildKind::kTriangle) {
            pointers[i] = bvh_make_node_pointer(end, BVH_NODE_TRIANGLE_0);
            write_triangle_node(words, m_in, child.first);
        } else {
            // One slot for the pair, referenced by its triangle 1 (bvh_layout.h
            // bvh_is_pair_pointer).
            const std::uint32_t lower = child.first, upper = child.first + 1;
            pointers[i] = bvh_make_node_pointer(end, BVH_NODE_TRIANGLE_0 + 1);
            write_triangle_node(words, m_in, p.left_first[i] ? lower : upper,
                                p.left_first[i] ? upper : lower, p.pair[i]);
        }
        end += 64;
    }
    return end;
}

void Encoder::write_box(const Pending& box, const std::uint32_t pointers[4]) {
    std::uint32_t* words = &m_image.words[box.offset / 4];
    if (box.plan.box16) {
        write_box16(words, box.plan, pointers);
        // Its triangle range, which box16 has no room for, in the range-record table.
        std::uint32_t* record = &m_image.words[bvh_range_record_word(
            m_image.range_table_offset / 4, bvh_make_node_pointer(box.offset, 0))];
        record[0] = box.binary_node.first;
        record[1] = box.binary_node.count;
        return;
    }
    std::uint32_t mask = 0;
    for (int i = 0; i < box.plan.count; ++i) {
        const BinaryNodeRef& child = box.plan.node[i];
        if (m_emissive_prefix[child.first + child.count] != m_emissive_prefix[child.first])
            mask |= 1u << i;
    }
    write_box32(words, box.plan, pointers, box.binary_node, mask);
}

// The image of `bvh` whose BVH order is `triangle_order` (the binary's own, copied or moved).
BvhImage encode(const BinaryBvh& bvh, std::vector<std::uint32_t> triangle_order,
                const scene::Scene& scene, int threads, const NodeFormat& format) {
    if (threads <= 0) threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    BvhImage image;
    image.format = format;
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

BvhImage encode_node_image(const BinaryBvh& bvh, const scene::Scene& scene, int threads,
                           const NodeFormat& format) {
    return encode(bvh, bvh.triangle_order, scene, threads, format);
}

BvhImage encode_node_image(BinaryBvh&& bvh, const scene::Scene& scene, int threads,
                           const NodeFormat& format) {
    std::vector<std::uint32_t> order = std::move(bvh.triangle_order);
    return encode(bvh, std::move(order), scene, threads, format);
}

std::uint64_t image_fingerprint(std::span<const std::uint32_t> words) {
    return scene::fingerprint_of(words);
}

}  // namespace bvhsim::bvh
