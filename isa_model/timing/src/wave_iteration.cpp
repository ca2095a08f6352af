// One wave iteration's lanes and lines, found when its ALU work is booked (simulate.cpp's event
// loop; the model in a page: ../README.md, "What is modelled" and "Speed").
#include <algorithm>
#include <cstdint>

#include "cache_access.h"
#include "simulator.h"

namespace bvhsim::timing {

using detail::kLineShift;
using detail::kNodeSlotBytes;
using detail::WaveSlot;

// The row the wave gathers next is read when its ALU work is booked, at least a memory
// latency after this issue, hundreds of events on a full GPU, by when it would have left the
// host's caches: ask for it now (at most 128 B).
void Simulator::prefetch_row(const WaveSlot& slot) {
    const auto* first = reinterpret_cast<const char*>(slot.pointers.data() + slot.row_start);
    const uint64_t bytes = sizeof(uint32_t) * slot.row_size;
    for (uint64_t at = 0; at < bytes; at += 64) __builtin_prefetch(first + at);
    __builtin_prefetch(first + bytes - 1);
    __builtin_prefetch(slot.row_sizes.data() + slot.iteration + 2);  // read at the gather
}

// This iteration's lanes and distinct lines, found when its ALU work is booked (the row was
// prefetched at the previous issue) and looked up at its issue. Counts booked here are the
// issue's: every booked iteration issues in the same dispatch.
// Compiled once per host vector width (BVHSIM_TIMING_HOT_PATH, simulator.h).
BVHSIM_TIMING_HOT_PATH void Simulator::prepare_iteration(uint64_t slot_id) {
    WaveSlot& slot = m_slots[slot_id];
    uint32_t* lines = slot_lines(slot_id);
    const uint32_t* pointers = gather_lanes(slot);
    slot.line_count = distinct_lines(pointers, slot.active, lines);
    for (uint64_t j = 0; j < slot.line_count; ++j) m_caches.prefetch_shared_sets(lines[j]);
}

// The active lanes' node pointers of this iteration (lane order, in the wave's rows) and the RA
// operation timing. Operation k enters the RA pipeline k cycles after the first, so the tail is
// the maximum of k + latency(type); a range read adds no operation, and with latency 0 (and
// every operation's latency at least 1) its term never exceeds an earlier operation's, so the
// loop has no branch. The lanes of each type are counted in one register, a byte per type.
const uint32_t* Simulator::gather_lanes(WaveSlot& slot) {
    const uint32_t* row = slot.pointers.data() + slot.row_start;
    const uint64_t active = slot.row_size;
    slot.active = active;
    slot.row_start += active;
    slot.row_size = slot.iteration + 1 < slot.iterations ? slot.row_sizes[slot.iteration + 1] : 0;
    uint64_t ra_tail = 0, ra_ops = 0, per_type = 0;
    for (uint64_t j = 0; j < active; ++j) {
        const uint32_t type = bvh_node_type(row[j]);
        ra_tail = std::max(ra_tail, ra_ops + m_latency[type]);
        ra_ops += type != kRangeReadType ? 1 : 0;
        per_type += uint64_t{1} << (8 * type);  // at most 32 lanes: a byte holds the count
    }
    static_assert(kWaveSize < 256 && BVH_NODE_BOX16 + 1 == BVH_NODE_BOX32 &&
                  BVH_NODE_TRIANGLE_3 == 3);
    auto lanes_of = [per_type](uint32_t type) { return (per_type >> (8 * type)) & 0xFF; };
    slot.ra_tail = ra_tail;
    slot.ra_ops = ra_ops;
    m_report.box_instructions += lanes_of(BVH_NODE_BOX16) + lanes_of(BVH_NODE_BOX32);
    m_report.triangle_instructions += lanes_of(0) + lanes_of(1) + lanes_of(2) + lanes_of(3);
    return row;
}

// The distinct lines of the distinct nodes of one wave instruction, in lane order of first use
// (relative line indices). Same node, same fetch; a box16 and a box32 at one index, which no
// BVH holds, fetch the size of the first.
uint64_t Simulator::distinct_lines(const uint32_t* pointers, uint64_t count, uint32_t* lines) {
    m_instruction_lines.clear();
    m_instruction_nodes.clear();
    uint64_t distinct = 0, nodes = 0, bytes_fetched = 0;
    for (uint64_t j = 0; j < count; ++j) {
        // Neighbouring lanes often share a node (a cheap test before the set's).
        if (j > 0 && pointers[j] == pointers[j - 1]) continue;
        if (!m_instruction_nodes.insert(bvh_node_index(pointers[j]))) continue;
        const uint32_t type = bvh_node_type(pointers[j]);
        nodes += type != kRangeReadType ? 1 : 0;
        const uint64_t bytes = bvh_node_slots(type) * kNodeSlotBytes;
        bytes_fetched += bytes;
        const uint64_t first = m_base_address + bvh_node_byte_offset(pointers[j]);
        const uint64_t last = first + bytes;
        for (uint64_t line_index = first >> kLineShift; line_index <= (last - 1) >> kLineShift;
             ++line_index) {
            const auto line = static_cast<uint32_t>(line_index - m_first_line);
            if (m_instruction_lines.insert(line)) lines[distinct++] = line;
        }
    }
    m_report.node_fetches += nodes;
    m_report.node_bytes += bytes_fetched;
    return distinct;
}

}  // namespace bvhsim::timing
