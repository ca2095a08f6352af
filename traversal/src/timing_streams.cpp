#include "bvhsim/traversal/timing_streams.h"

namespace bvhsim::traversal {

void append_streams(timing::InstructionStreams& streams, std::span<const BvhTraversalRay> rays,
                    std::span<const uint64_t> offsets, std::span<const uint32_t> pointers) {
    if (streams.offsets.empty()) streams.offsets.push_back(0);
    const uint64_t base = streams.offsets.back();
    for (size_t i = 0; i + 1 < offsets.size(); ++i)
        streams.offsets.push_back(base + offsets[i + 1]);
    streams.node_pointers.insert(streams.node_pointers.end(), pointers.begin(), pointers.end());
    for (const auto& ray : rays) streams.lod = streams.lod || (ray.flags & BVH_RAY_LOD) != 0;
}

}  // namespace bvhsim::traversal
