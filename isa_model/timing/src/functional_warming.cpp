// Functional warming (simulate.h, FrameSimulator::warm; isa_model/timing/README.md, "Ray
// density"): rays of the frame that are not timed still pass their lines through the caches,
// as a sampled simulation warms its caches between its detailed samples (SMARTS, Wunderlich,
// Falsafi, Falsafi and Hoe, ISCA 2003).
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "simulator.h"

namespace bvhsim::timing {

using namespace detail;

// The rays' lines in the order the model would look them up: wave by wave (32 rays, in ray
// order), iteration by iteration, each iteration's distinct lines in lane order. Wave w of the
// frame's warm waves goes to CU w % CUs: which CU runs a wave depends on timing the warm rays
// are not given, and round robin spreads them as the initial fill does.
void Simulator::warm(std::span<const uint64_t> offsets, std::span<const uint32_t> pointers) {
    if (!m_open) throw std::logic_error("timing model: warm without begin_dispatch");
    if (offsets.empty()) throw std::invalid_argument("instruction streams: offsets is empty");
    for (size_t i = 1; i < offsets.size(); ++i)
        if (offsets[i] < offsets[i - 1])
            throw std::invalid_argument("instruction streams: offsets decrease at ray " +
                                        std::to_string(i - 1));
    if (offsets.back() - offsets.front() != pointers.size())
        throw std::invalid_argument("instruction streams: offsets.back() != node_pointers.size()");
    WarmBlock block;
    block.position = m_rays;
    const uint64_t rays = offsets.size() - 1;
    std::vector<uint32_t> row(kWaveSize), lines(2 * kWaveSize);
    for (uint64_t first = 0; first < rays; first += kWaveSize) {
        const uint64_t lanes = std::min<uint64_t>(kWaveSize, rays - first);
        const uint64_t cu = m_warm_waves++ % m_machine.compute_units;
        uint64_t iterations = 0;
        for (uint64_t lane = 0; lane < lanes; ++lane)
            iterations = std::max(iterations, offsets[first + lane + 1] - offsets[first + lane]);
        for (uint64_t k = 0; k < iterations; ++k) {
            uint64_t active = 0;
            for (uint64_t lane = 0; lane < lanes; ++lane) {
                const uint64_t begin = offsets[first + lane] - offsets.front();
                if (begin + k < offsets[first + lane + 1] - offsets.front())
                    row[active++] = pointers[begin + k];
            }
            const uint64_t count = distinct_lines(row.data(), active, lines.data(), false);
            for (uint64_t j = 0; j < count; ++j) block.entries.push_back(cu << 32 | lines[j]);
        }
    }
    if (!block.entries.empty()) m_warm_blocks.push_back(std::move(block));
}

// Every pending block appended before ray `before_ray`, in order, with its data ready at
// `cycle` (the cycle the wave that follows it starts, or the dispatch's end).
void Simulator::apply_warm_blocks(uint64_t before_ray, uint64_t cycle) {
    while (m_warm_applied < m_warm_blocks.size() &&
           m_warm_blocks[m_warm_applied].position < before_ray) {
        for (uint64_t entry : m_warm_blocks[m_warm_applied].entries)
            m_caches.warm(entry >> 32, static_cast<uint32_t>(entry), cycle);
        m_warm_blocks[m_warm_applied].entries = {};
        ++m_warm_applied;
    }
    if (m_warm_applied == m_warm_blocks.size()) {
        m_warm_blocks.clear();
        m_warm_applied = 0;
    }
}

}  // namespace bvhsim::timing
