// bvh_validator.cpp: see bvh_validator.h. An iterative post-order walk (a corrupted image
// cannot overflow the C++ stack): each box frame collects its children's summaries, then the
// box's own fields are checked against them.
#include "bvhsim/bvh/bvh_validator.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "bvh_layout.h"
#include "bvhsim/bvh/aabb.h"

namespace bvhsim::bvh {

namespace {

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
          m_slots_seen(words.size() / 16, 0),
          m_triangles_seen(emissive.size(), 0) {}
    ValidationReport run();

  private:
    void report(std::uint64_t offset, std::string message);
    bool claim(std::uint64_t offset, std::uint32_t slots, std::uint64_t parent, int child);
    Summary visit_triangle(std::uint32_t pointer, std::uint64_t parent, int child);
    Summary finish_box(const BoxFrame& frame);
    void check_child_box(std::uint64_t offset, int child, const Summary& summary);
    void check_ranges_and_mask(std::uint64_t offset, const BoxFrame& frame);
    void check_every_triangle_seen();
    float f32(std::uint64_t word) const { return bvh_as_f32(m_words[word]); }

    std::span<const std::uint32_t> m_words;
    std::span<const std::uint8_t> m_emissive;
    const ValidationOptions& m_options;
    std::vector<std::uint8_t> m_slots_seen;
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
        report(parent, who() + ": pointer outside the image (" +
                           std::to_string(m_words.size() * 4) + " bytes)");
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

Summary Validator::visit_triangle(std::uint32_t pointer, std::uint64_t parent, int child) {
    Summary summary;
    const std::uint64_t offset = bvh_node_byte_offset(pointer);
    if (!claim(offset, 1, parent, child)) return summary;
    const std::uint64_t w = offset / 4;
    const std::uint32_t primitive = m_words[w + BVH_TRIANGLE_PRIMITIVE_WORD];
    if (m_words[w + BVH_TRIANGLE_ID_WORD] != BVH_TRIANGLE_ID_IDENTITY)
        report(offset,
               "triangle ID dword is " + hex(m_words[w + BVH_TRIANGLE_ID_WORD]) + ", not 9");
    if (primitive >= m_emissive.size()) {
        report(offset, "primitive index " + std::to_string(primitive) + " out of range");
        return summary;
    }
    if (m_triangles_seen[primitive]++)
        report(offset, "triangle " + std::to_string(primitive) + " reached more than once");
    for (int corner = 0; corner < 3; ++corner)
        summary.bounds.extend(
            glm::vec3(f32(w + 3 * corner), f32(w + 3 * corner + 1), f32(w + 3 * corner + 2)));
    if (m_options.scene && primitive < m_options.triangle_order.size()) {
        for (int corner = 0; corner < 3; ++corner) {
            const glm::vec3 expected =
                m_options.scene->vertex(m_options.triangle_order[primitive], corner);
            const glm::vec3 stored(f32(w + 3 * corner), f32(w + 3 * corner + 1),
                                   f32(w + 3 * corner + 2));
            if (std::memcmp(&expected, &stored, sizeof stored) != 0)
                report(offset, "vertex " + std::to_string(corner) +
                                   " differs from scene triangle " +
                                   std::to_string(m_options.triangle_order[primitive]));
        }
    }
    summary.valid = true;
    summary.first = primitive;
    summary.count = 1;
    summary.emissive = m_emissive[primitive] != 0;
    return summary;
}

void Validator::check_child_box(std::uint64_t offset, int child, const Summary& summary) {
    const std::uint64_t w = offset / 4 + BVH_BOX32_BOUNDS_WORD + 6 * child;
    for (int axis = 0; axis < 3; ++axis) {
        const float lo = f32(w + axis), hi = f32(w + 3 + axis);
        // Written as !(a <= b) so that a NaN bound is a violation too.
        if (!(lo <= summary.bounds.lo[axis]) || !(summary.bounds.hi[axis] <= hi)) {
            report(offset, "child " + std::to_string(child) +
                               " box does not contain its subtree on axis " + "xyz"[axis] + " ([" +
                               std::to_string(lo) + ", " + std::to_string(hi) + "] vs [" +
                               std::to_string(summary.bounds.lo[axis]) + ", " +
                               std::to_string(summary.bounds.hi[axis]) + "])");
            return;
        }
    }
}

void Validator::check_ranges_and_mask(std::uint64_t offset, const BoxFrame& frame) {
    const std::uint64_t w = offset / 4;
    const std::uint32_t first = m_words[w + BVH_BOX32_FIRST_TRIANGLE_WORD];
    const std::uint32_t count = m_words[w + BVH_BOX32_TRIANGLE_COUNT_WORD];
    const std::uint32_t mask = m_words[w + BVH_BOX32_EMISSIVE_MASK_WORD];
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
        report(offset, "emissive mask " + hex(mask) + ", expected " + hex(expected_mask));
}

Summary Validator::finish_box(const BoxFrame& frame) {
    const std::uint64_t w = frame.offset / 4;
    Summary summary;
    summary.valid = true;
    for (int i = 0; i < 4; ++i) {
        if (m_words[w + i] == BVH_INVALID_NODE) {
            for (int k = 0; k < 6; ++k)
                if (!std::isnan(f32(w + BVH_BOX32_BOUNDS_WORD + 6 * i + k))) {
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
        check_child_box(frame.offset, i, child);
        summary.bounds.extend(child.bounds);
        summary.emissive = summary.emissive || child.emissive;
    }
    check_ranges_and_mask(frame.offset, frame);
    summary.first = m_words[w + BVH_BOX32_FIRST_TRIANGLE_WORD];
    summary.count = m_words[w + BVH_BOX32_TRIANGLE_COUNT_WORD];
    return summary;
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
    if (m_words.size() < BVH_BOX32_WORDS || m_words.size() % 16 != 0) {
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
        const int i = frame.next_child++;
        const std::uint32_t pointer = m_words[frame.offset / 4 + i];
        if (pointer == BVH_INVALID_NODE) continue;
        const std::uint32_t type = bvh_node_type(pointer);
        if (type == BVH_NODE_TRIANGLE_0) {
            frame.children[i] = visit_triangle(pointer, frame.offset, i);
        } else if (type == BVH_NODE_BOX32) {
            const std::uint64_t offset = bvh_node_byte_offset(pointer);
            if (claim(offset, 2, frame.offset, i)) stack.push_back({offset, i, 0, {}});
        } else {
            report(frame.offset, "child " + std::to_string(i) + " has node type " +
                                     std::to_string(type) +
                                     " (only box32 = 5 and triangle type 0 are built)");
        }
    }
    if (root.valid && (root.first != 0 || root.count != m_emissive.size()))
        report(0, "the root's range [" + std::to_string(root.first) + ", +" +
                      std::to_string(root.count) + ") is not all " +
                      std::to_string(m_emissive.size()) + " triangles");
    check_every_triangle_seen();
    return m_report;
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
    const ValidationReport report = validate_node_image(image.words, image.emissive, options);
    if (!report.ok()) throw std::runtime_error("invalid node memory image: " + report.summary());
}

}  // namespace bvhsim::bvh
