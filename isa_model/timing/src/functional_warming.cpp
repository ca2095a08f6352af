// Functional warming (simulate.h: warm_lines, FrameSimulator::warm; isa_model/timing/README.md,
// "Ray density"): rays of the frame that are not timed still pass their lines through the
// shared caches, as a sampled simulation warms its caches between its detailed samples
// (SMARTS, Wunderlich, Falsafi, Falsafi and Hoe, ISCA 2003).
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "simulator.h"

namespace bvhsim::timing {

using namespace detail;

namespace {

void check_streams(std::span<const uint64_t> offsets, std::span<const uint32_t> pointers) {
    if (offsets.empty()) throw std::invalid_argument("instruction streams: offsets is empty");
    for (size_t i = 1; i < offsets.size(); ++i)
        if (offsets[i] < offsets[i - 1])
            throw std::invalid_argument("instruction streams: offsets decrease at ray " +
                                        std::to_string(i - 1));
    if (offsets.back() - offsets.front() != pointers.size())
        throw std::invalid_argument("instruction streams: offsets.back() != node_pointers.size()");
}

// The lines of one node, counted from the line of `base_address` (Simulator::distinct_lines).
struct NodeLines {
    uint64_t first = 0, last = 0;  // inclusive
};
NodeLines node_lines(uint32_t pointer, uint64_t base_address) {
    const uint64_t first = base_address + bvh_node_byte_offset(pointer);
    const uint64_t end = first + bvh_node_slots(bvh_node_type(pointer)) * kNodeSlotBytes;
    const uint64_t origin = base_address >> kLineShift;
    return {(first >> kLineShift) - origin, ((end - 1) >> kLineShift) - origin};
}

}  // namespace

// Walks the rays backwards (the last ray first, its stream from its end, a node's lines from
// the last), keeping each line the first time it is met: that is its last use. Reversed, the
// kept lines are in the order of their last uses.
WarmLines warm_lines(std::span<const uint64_t> offsets, std::span<const uint32_t> pointers,
                     uint64_t base_address) {
    check_streams(offsets, pointers);
    WarmLines out;
    out.base_address = base_address;
    uint64_t highest = 0;
    for (uint32_t pointer : pointers)
        highest = std::max(highest, node_lines(pointer, base_address).last);
    std::vector<bool> seen(pointers.empty() ? 0 : highest + 1, false);
    for (size_t j = pointers.size(); j-- > 0;) {
        if (j + 1 < pointers.size() && pointers[j] == pointers[j + 1]) continue;
        const NodeLines node = node_lines(pointers[j], base_address);
        for (uint64_t line = node.last + 1; line-- > node.first;) {
            if (seen[line]) continue;
            seen[line] = true;
            out.lines.push_back(static_cast<uint32_t>(line));
        }
    }
    std::reverse(out.lines.begin(), out.lines.end());
    return out;
}

// The lines of `first` that `second` does not use again keep their order before all of
// `second`'s: their last uses are in `first`.
WarmLines concatenate(const WarmLines& first, const WarmLines& second) {
    if (first.base_address != second.base_address)
        throw std::invalid_argument("warm lines: concatenated runs of another base_address");
    uint32_t highest = 0;
    for (uint32_t line : second.lines) highest = std::max(highest, line);
    std::vector<bool> later(second.lines.empty() ? 0 : size_t{highest} + 1, false);
    for (uint32_t line : second.lines) later[line] = true;
    WarmLines out;
    out.base_address = first.base_address;
    out.lines.reserve(first.lines.size() + second.lines.size());
    for (uint32_t line : first.lines)
        if (line >= later.size() || !later[line]) out.lines.push_back(line);
    out.lines.insert(out.lines.end(), second.lines.begin(), second.lines.end());
    return out;
}

void Simulator::warm(std::shared_ptr<const WarmLines> lines) {
    if (!m_open) throw std::logic_error("timing model: warm without begin_dispatch");
    if (!lines) throw std::invalid_argument("timing model: warm without lines");
    if (lines->base_address != m_base_address)
        throw std::invalid_argument("timing model: warm lines of another base_address");
    if (!lines->lines.empty()) m_warm_blocks.push_back({m_rays, std::move(lines)});
}

// Every pending block appended before ray `before_ray`, in order, with its data ready at
// `cycle` (the cycle the wave that follows it starts, or the dispatch's end).
void Simulator::apply_warm_blocks(uint64_t before_ray, uint64_t cycle) {
    while (m_warm_applied < m_warm_blocks.size() &&
           m_warm_blocks[m_warm_applied].position < before_ray) {
        for (uint32_t line : m_warm_blocks[m_warm_applied].lines->lines)
            m_caches.warm_shared(line, cycle);
        m_warm_blocks[m_warm_applied].lines.reset();
        ++m_warm_applied;
    }
    if (m_warm_applied == m_warm_blocks.size()) {
        m_warm_blocks.clear();
        m_warm_applied = 0;
    }
}

}  // namespace bvhsim::timing
