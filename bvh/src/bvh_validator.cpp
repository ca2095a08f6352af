// bvh_validator.cpp: see bvh_validator.h. An iterative post-order walk (a corrupted image
// cannot overflow the C++ stack): each box frame collects its children's summaries, then the
// box's own fields are checked against them.
#include "bvhsim/bvh/bvh_validator.h"

#include "bvhsim/bvh/coverage_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "bvh_intersect.h"
#include "bvhsim/bvh/aabb.h"
#include "triangle_pair_fit.h"

namespace bvhsim::bvh {

namespace {

// The rotation whose swizzle `id_byte` is, or -1 (triangle_pair_fit.h rotation_id_byte).
int stored_rotation(std::uint32_t id_byte) {
    for (int r = 0; r < 3; ++r)
        if (rotation_id_byte(r) == id_byte) return r;
    return -1;
}

/// What a subtree really holds, computed from its triangle nodes.
struct Summary {
    bool valid = false;  ///< false: the subtree could not be read (already reported)
    Aabb bounds;
    std::uint32_t first = 0, count = 0;
    bool emissive = false;
};

struct BoxFrame {
    std::uint64_t offset;
    int parent_slot;  ///< which child of the frame below this is; -1 for the root
    int next_child = 0;
    Summary children[4];
    bool box16 = false;
};

std::string hex(std::uint64_t value) {
    char text[24];
    std::snprintf(text, sizeof text, "0x%llx", static_cast<unsigned long long>(value));
    return text;
}

class Validator {
  public:
    Validator(std::span<const std::uint32_t> words, std::span<const std::uint8_t> emissive,
              const ValidationOptions& options)
        : m_words(words),
          m_emissive(emissive),
          m_options(options),
          m_node_words(options.range_table_offset ? options.range_table_offset / 4 : words.size()),
          m_slots_seen(m_node_words / 16, 0),
          m_box16_slots(m_node_words / 16, 0),
          m_triangles_seen(emissive.size(), 0) {}
    ValidationReport run();

  private:
    void report(std::uint64_t offset, std::string message);
    bool claim(std::uint64_t offset, std::uint32_t slots, std::uint64_t parent, int child);
    Summary visit_triangle(std::uint32_t pointer, const BoxFrame& parent, int child);
    bool visit_one_triangle(std::uint64_t offset, std::uint32_t type, Summary& summary);
    bool check_triangle_node(std::uint32_t pointer, const BoxFrame& parent, int child);
    void check_vertices(std::uint64_t offset, std::uint32_t type, std::uint32_t primitive);
    void visit_child(BoxFrame& frame, int i, std::vector<BoxFrame>& stack);
    Summary finish_box(const BoxFrame& frame);
    void check_child_box(const BoxFrame& frame, const BvhBoxBounds& boxes, int child,
                         const Summary& summary);
    void check_ranges_and_mask(const BoxFrame& frame, std::uint32_t first, std::uint32_t count);
    bool read_range(const BoxFrame& frame, std::uint32_t& first, std::uint32_t& count);
    void check_every_triangle_seen();
    void check_range_table();
    float f32(std::uint64_t word) const { return bvh_as_f32(m_words[word]); }

    std::span<const std::uint32_t> m_words;
    std::span<const std::uint8_t> m_emissive;
    const ValidationOptions& m_options;
    std::uint64_t m_node_words;  ///< words before the range-record table
    std::vector<std::uint8_t> m_slots_seen;
    std::vector<std::uint8_t> m_box16_slots;  ///< 1 at the slot of each box16 node
    std::vector<std::uint8_t> m_triangles_seen;
    ValidationReport m_report;
};

void Validator::report(std::uint64_t offset, std::string message) {
    if (m_report.violations.size() < m_options.max_reported)
        m_report.violations.push_back({offset, std::move(message)});
    ++m_report.total;
}

/// Marks the 64-byte slots of a node as reached; false when out of range or already reached.
bool Validator::claim(std::uint64_t offset, std::uint32_t slots, std::uint64_t parent, int child) {
    const std::uint64_t first = offset / 64;
    const auto who = [&] { return "child " + std::to_string(child) + " -> " + hex(offset); };
    if (first + slots > m_slots_seen.size()) {
        report(parent, who() + ": pointer outside the image's nodes (" +
                           std::to_string(m_node_words * 4) + " bytes)");
        return false;
    }
    for (std::uint32_t s = 0; s < slots; ++s) {
        if (m_slots_seen[first + s]) {
            report(parent, who() + ": node reached twice (cycle, sharing or overlap)");
            return false;
        }
    }
    for (std::uint32_t s = 0; s < slots; ++s) m_slots_seen[first + s] = 1;
    return true;
}

// A triangle pointer claims its node: type 0 a node of one triangle, type 1 a paired node as a
// whole, both its triangles (bvh_layout.h bvh_is_pair_pointer; docs/bvh_formats.md).
bool Validator::check_triangle_node(std::uint32_t pointer, const BoxFrame& parent, int child) {
    const std::uint64_t offset = bvh_node_byte_offset(pointer);
    const std::uint64_t w = offset / 4;
    const bool pair = bvh_is_pair_pointer(pointer);
    if (!claim(offset, 1, parent.offset, child)) return false;
    if (w + BVH_TRIANGLE_WORDS > m_node_words) return false;
    // Each ID byte in use is a rotation's swizzle (triangle_pair_fit.h rotation_id_byte), the
    // others zero: byte 0 always, byte 1 for a pair.
    const std::uint32_t id = m_words[w + BVH_TRIANGLE_ID_WORD];
    const std::uint32_t used = pair ? 0xffffu : 0xffu;
    const bool bytes_valid =
        stored_rotation(id & 0xffu) >= 0 && (!pair || stored_rotation((id >> 8) & 0xffu) >= 0);
    if ((id & ~used) != 0u || !bytes_valid)
        report(offset, "triangle ID dword is " + hex(id) + ", not a rotation's swizzle per type" +
                           (pair ? " (a pair)" : ""));
    return true;
}

void Validator::check_vertices(std::uint64_t offset, std::uint32_t type, std::uint32_t primitive) {
    if (!m_options.scene || primitive >= m_options.triangle_order.size()) return;
    const std::uint64_t w = offset / 4;
    // Stored corner k is the scene triangle's vertex k + r, r the rotation its ID byte names.
    const int rotation =
        std::max(0, stored_rotation((m_words[w + BVH_TRIANGLE_ID_WORD] >> (8u * type)) & 0xffu));
    for (std::uint32_t corner = 0; corner < 3; ++corner) {
        const std::uint64_t v = w + 3 * bvh_triangle_vertex_slot(type, corner);
        const glm::vec3 expected = m_options.scene->vertex(
            m_options.triangle_order[primitive], (static_cast<int>(corner) + rotation) % 3);
        const glm::vec3 stored(f32(v), f32(v + 1), f32(v + 2));
        if (std::memcmp(&expected, &stored, sizeof stored) != 0)
            report(offset, "triangle type " + std::to_string(type) + " vertex " +
                               std::to_string(corner) + " differs from scene triangle " +
                               std::to_string(m_options.triangle_order[primitive]) +
                               (type == 1u ? " (the pair does not share its edge)" : ""));
    }
}

// One triangle of a claimed node, as type `type` reads it; false when its index is unusable.
bool Validator::visit_one_triangle(std::uint64_t offset, std::uint32_t type, Summary& summary) {
    const std::uint32_t primitive = m_words[offset / 4 + BVH_TRIANGLE_PRIMITIVE_WORD + type];
    if (primitive >= m_emissive.size()) {
        report(offset, "primitive index " + std::to_string(primitive) + " out of range");
        return false;
    }
    if (m_triangles_seen[primitive]++)
        report(offset, "triangle " + std::to_string(primitive) + " reached more than once");
    for (std::uint32_t corner = 0; corner < 3; ++corner) {
        const std::uint64_t v = offset / 4 + 3 * bvh_triangle_vertex_slot(type, corner);
        summary.bounds.extend(glm::vec3(f32(v), f32(v + 1), f32(v + 2)));
    }
    check_vertices(offset, type, primitive);
    summary.first = summary.count == 0 ? primitive : std::min(summary.first, primitive);
    summary.count += 1;
    summary.emissive = summary.emissive || m_emissive[primitive] != 0;
    return true;
}

// A triangle child: one triangle (type 0) or a pair (type 1: triangles 1 and 0), whose two
// triangles must be consecutive in BVH order, as every child's range is contiguous.
Summary Validator::visit_triangle(std::uint32_t pointer, const BoxFrame& parent, int child) {
    Summary summary;
    if (!check_triangle_node(pointer, parent, child)) return summary;
    const std::uint64_t offset = bvh_node_byte_offset(pointer);
    const bool pair = bvh_is_pair_pointer(pointer);
    if (pair && !visit_one_triangle(offset, 1u, summary)) return Summary{};
    if (!visit_one_triangle(offset, 0u, summary)) return Summary{};
    if (pair) {
        const std::uint32_t* primitive = &m_words[offset / 4 + BVH_TRIANGLE_PRIMITIVE_WORD];
        if (primitive[0] == primitive[1]) {
            report(offset, "a pair names one triangle twice");
            return Summary{};
        }
        if (std::max(primitive[0], primitive[1]) != summary.first + 1u)
            report(offset, "a pair's triangles are not consecutive in BVH order");
    }
    summary.valid = true;
    return summary;
}

void Validator::check_child_box(const BoxFrame& frame, const BvhBoxBounds& boxes, int child,
                                const Summary& summary) {
    for (int axis = 0; axis < 3; ++axis) {
        const float lo = boxes.min[axis][child], hi = boxes.max[axis][child];
        // Written as !(a <= b) so that a NaN bound is a violation too.
        if (!(lo <= summary.bounds.lo[axis]) || !(summary.bounds.hi[axis] <= hi)) {
            report(frame.offset, "child " + std::to_string(child) + (frame.box16 ? " fp16" : "") +
                                     " box does not contain its subtree on axis " + "xyz"[axis] +
                                     " ([" + std::to_string(lo) + ", " + std::to_string(hi) +
                                     "] vs [" + std::to_string(summary.bounds.lo[axis]) + ", " +
                                     std::to_string(summary.bounds.hi[axis]) + "])");
            return;
        }
    }
}

// A box32 node's range is in its bytes 112..119; a box16 node's in its range record.
bool Validator::read_range(const BoxFrame& frame, std::uint32_t& first, std::uint32_t& count) {
    if (!frame.box16) {
        first = m_words[frame.offset / 4 + BVH_BOX32_FIRST_TRIANGLE_WORD];
        count = m_words[frame.offset / 4 + BVH_BOX32_TRIANGLE_COUNT_WORD];
        return true;
    }
    const std::uint64_t record =
        bvh_range_record_word(m_node_words, bvh_make_node_pointer(frame.offset, 0));
    if (!m_options.range_table_offset || record + 2 > m_words.size()) {
        report(frame.offset, "a box16 node without a range record");
        return false;
    }
    first = m_words[record];
    count = m_words[record + 1];
    return true;
}

void Validator::check_ranges_and_mask(const BoxFrame& frame, std::uint32_t first,
                                      std::uint32_t count) {
    const std::uint64_t offset = frame.offset;
    const std::uint64_t w = offset / 4;
    // box16 has no mask: its subtree must hold no emitter (its mask is 0 by construction).
    const std::uint32_t mask = frame.box16 ? 0u : m_words[w + BVH_BOX32_EMISSIVE_MASK_WORD];
    std::uint32_t expected_mask = 0;
    std::uint64_t next = first;
    bool readable = true;
    for (int i = 0; i < 4; ++i) {
        const Summary& child = frame.children[i];
        if (m_words[w + i] == BVH_INVALID_NODE) continue;
        if (!child.valid) {
            readable = false;
            continue;
        }
        if (child.emissive) expected_mask |= 1u << i;
        if (readable && child.first != next)
            report(offset, "child " + std::to_string(i) + " range starts at " +
                               std::to_string(child.first) + ", expected " + std::to_string(next) +
                               " (ranges must be contiguous)");
        next = static_cast<std::uint64_t>(child.first) + child.count;
    }
    if (readable && next != static_cast<std::uint64_t>(first) + count)
        report(offset, "children cover triangles up to " + std::to_string(next) +
                           ", the node's range [" + std::to_string(first) + ", +" +
                           std::to_string(count) + ") ends elsewhere");
    if (readable && mask != expected_mask)
        report(offset,
               std::string(frame.box16 ? "a box16 node over an emitter: mask " : "emissive mask ") +
                   hex(expected_mask) + " needed, " + hex(mask) + " stored");
}

Summary Validator::finish_box(const BoxFrame& frame) {
    const std::uint64_t w = frame.offset / 4;
    const BvhNodeMemory memory{m_words.data(), m_words.size(), nullptr, 0};
    BvhBoxBounds boxes;
    bvh_load_child_boxes(&memory, w, frame.box16 ? BVH_NODE_BOX16 : BVH_NODE_BOX32, &boxes);
    Summary summary;
    summary.valid = true;
    for (int i = 0; i < 4; ++i) {
        if (m_words[w + i] == BVH_INVALID_NODE) {
            for (int a = 0; a < 3; ++a)
                if (!std::isnan(boxes.min[a][i]) || !std::isnan(boxes.max[a][i])) {
                    report(frame.offset,
                           "empty child slot " + std::to_string(i) + " has a non-NaN box");
                    break;
                }
            continue;
        }
        const Summary& child = frame.children[i];
        if (!child.valid) {
            summary.valid = false;
            continue;
        }
        check_child_box(frame, boxes, i, child);
        summary.bounds.extend(child.bounds);
        summary.emissive = summary.emissive || child.emissive;
    }
    std::uint32_t first = 0, count = 0;
    if (!read_range(frame, first, count)) return Summary{};
    check_ranges_and_mask(frame, first, count);
    summary.first = first;
    summary.count = count;
    return summary;
}

// Records of slots that hold no box16 node are 0 (a shader reading one would see an empty
// range, never another node's).
void Validator::check_range_table() {
    if (!m_options.range_table_offset) return;
    if (m_options.range_table_offset % 64 != 0 ||
        m_node_words / 16 * BVH_RANGE_RECORD_WORDS > m_words.size() - m_node_words) {
        report(m_options.range_table_offset, "the range-record table does not fit the image");
        return;
    }
    for (std::uint64_t slot = 0; slot < m_box16_slots.size(); ++slot) {
        const std::uint64_t record = m_node_words + BVH_RANGE_RECORD_WORDS * slot;
        if (!m_box16_slots[slot] && (m_words[record] != 0 || m_words[record + 1] != 0)) {
            report(record * 4,
                   "range record of slot " + std::to_string(slot) + " (no box16 node) is not 0");
            return;
        }
    }
}

void Validator::check_every_triangle_seen() {
    std::size_t missing = 0;
    for (std::size_t t = 0; t < m_triangles_seen.size(); ++t) {
        if (m_triangles_seen[t] != 0) continue;
        if (missing++ < 4)
            report(0, "triangle " + std::to_string(t) + " is not reachable from the root");
    }
    if (missing > 4) report(0, std::to_string(missing - 4) + " more triangles are not reachable");
}

ValidationReport Validator::run() {
    if (m_words.size() < BVH_BOX32_WORDS || m_words.size() % 16 != 0 ||
        m_node_words > m_words.size() || m_node_words < BVH_BOX32_WORDS) {
        report(0, "the image is not a whole number of 64-byte slots holding a box32 root");
        return m_report;
    }
    m_slots_seen[0] = m_slots_seen[1] = 1;
    std::vector<BoxFrame> stack = {{0, -1, 0, {}}};
    Summary root;
    while (!stack.empty()) {
        BoxFrame& frame = stack.back();
        if (frame.next_child == 4) {
            const Summary summary = finish_box(frame);
            const int slot = frame.parent_slot;
            stack.pop_back();
            if (stack.empty())
                root = summary;
            else
                stack.back().children[slot] = summary;
            continue;
        }
        visit_child(frame, frame.next_child++, stack);
    }
    if (root.valid && (root.first != 0 || root.count != m_emissive.size()))
        report(0, "the root's range [" + std::to_string(root.first) + ", +" +
                      std::to_string(root.count) + ") is not all " +
                      std::to_string(m_emissive.size()) + " triangles");
    check_every_triangle_seen();
    check_range_table();
    return m_report;
}

// Child i of the box on top of `stack` (which may grow: `frame` is not used after a push).
void Validator::visit_child(BoxFrame& frame, int i, std::vector<BoxFrame>& stack) {
    const std::uint32_t pointer = m_words[frame.offset / 4 + i];
    if (pointer == BVH_INVALID_NODE) return;
    const std::uint32_t type = bvh_node_type(pointer);
    if (type <= 1u) {
        frame.children[i] = visit_triangle(pointer, frame, i);
    } else if (bvh_is_box_type(type)) {
        const std::uint64_t offset = bvh_node_byte_offset(pointer);
        const bool box16 = type == BVH_NODE_BOX16;
        if (!claim(offset, box16 ? 1 : 2, frame.offset, i)) return;
        if (box16) m_box16_slots[offset / 64] = 1;
        stack.push_back({offset, i, 0, {}, box16});
    } else {
        report(frame.offset, "child " + std::to_string(i) + " has node type " +
                                 std::to_string(type) +
                                 " (only box32 = 5, box16 = 4 and triangle types 0, 1 are built)");
    }
}

}  // namespace

std::string ValidationReport::summary() const {
    if (ok()) return "ok";
    std::string text = std::to_string(total) + " violation(s)";
    if (!violations.empty())
        text +=
            "; first: @" + hex(violations.front().byte_offset) + ": " + violations.front().message;
    return text;
}

ValidationReport validate_node_image(std::span<const std::uint32_t> words,
                                     std::span<const std::uint8_t> emissive_bvh_order,
                                     const ValidationOptions& options) {
    return Validator(words, emissive_bvh_order, options).run();
}

void check_node_image(const BvhImage& image, const scene::Scene* scene) {
    ValidationOptions options;
    options.scene = scene;
    options.triangle_order = image.triangle_order;
    options.range_table_offset = image.range_table_offset;
    const ValidationReport report = validate_node_image(image.words, image.emissive, options);
    if (!report.ok()) throw std::runtime_error("invalid node memory image: " + report.summary());
    check_coverage_table(image);
}

void check_coverage_table(const BvhImage& image) {
    if (image.coverage.empty()) return;
    const std::vector<std::uint32_t> expected = coverage_table(image.words, image.node_bytes(), 0);
    if (expected.size() != image.coverage.size())
        throw std::runtime_error(
            "invalid coverage table: " + std::to_string(image.coverage.size()) + " words for " +
            std::to_string(expected.size()) + " expected");
    for (std::size_t w = 0; w < expected.size(); ++w)
        if (expected[w] != image.coverage[w])
            throw std::runtime_error("invalid coverage table: word " + std::to_string(w) +
                                     " differs from its recomputation");
}

}  // namespace bvhsim::bvh
