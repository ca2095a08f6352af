// Checks and builders for the timing model's input (instruction_streams.h).
#include <limits>
#include <stdexcept>
#include <string>

#include "bvhsim/timing/instruction_streams.h"

namespace bvhsim::timing {

uint64_t ray_count(const InstructionStreams& streams) {
    return streams.offsets.empty() ? 0 : streams.offsets.size() - 1;
}

void validate_streams(const InstructionStreams& streams) {
    const auto fail = [](const std::string& what) {
        throw std::invalid_argument("instruction streams: " + what);
    };
    if (streams.offsets.empty()) fail("offsets must hold rays + 1 entries, got none");
    if (streams.offsets.front() != 0) fail("offsets[0] must be 0");
    for (size_t i = 1; i < streams.offsets.size(); ++i) {
        if (streams.offsets[i] < streams.offsets[i - 1]) {
            fail("offsets decrease at ray " + std::to_string(i - 1));
        }
    }
    if (streams.offsets.back() != streams.node_pointers.size()) {
        fail("offsets.back() = " + std::to_string(streams.offsets.back()) + " but there are " +
             std::to_string(streams.node_pointers.size()) + " node pointers");
    }
    // A node pointer reaches at most 2^35 + 128 bytes past the base.
    constexpr uint64_t kReach = 1ull << 36;
    if (streams.base_address > std::numeric_limits<uint64_t>::max() - kReach) {
        fail("base_address leaves no room for the node memory in a 64-bit address space");
    }
}

InstructionStreams streams_from_rays(const std::vector<std::vector<uint32_t>>& per_ray, bool lod,
                                     uint64_t base_address) {
    InstructionStreams streams;
    streams.lod = lod;
    streams.base_address = base_address;
    streams.offsets.reserve(per_ray.size() + 1);
    streams.offsets.push_back(0);
    for (const std::vector<uint32_t>& ray : per_ray) {
        streams.node_pointers.insert(streams.node_pointers.end(), ray.begin(), ray.end());
        streams.offsets.push_back(streams.node_pointers.size());
    }
    return streams;
}

}  // namespace bvhsim::timing
