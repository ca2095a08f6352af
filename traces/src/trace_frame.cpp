#include "bvhsim/traces/trace_frame.h"

#include <stdexcept>

namespace bvhsim::traces {

void append_block_streams(timing::InstructionStreams& streams, const TraceBlock& block) {
    if (streams.offsets.empty()) streams.offsets.push_back(0);
    size_t next_read = 0;
    for (size_t i = 0; i + 1 < block.stream_offsets.size(); ++i) {
        streams.node_pointers.insert(
            streams.node_pointers.end(),
            block.stream_pointers.begin() + static_cast<ptrdiff_t>(block.stream_offsets[i]),
            block.stream_pointers.begin() + static_cast<ptrdiff_t>(block.stream_offsets[i + 1]));
        if (next_read < block.range_reads.size() && block.range_reads[next_read].ray == i)
            streams.node_pointers.push_back(block.range_reads[next_read++].pointer);
        streams.offsets.push_back(streams.node_pointers.size());
    }
    for (const auto& ray : block.rays) streams.lod = streams.lod || (ray.flags & BVH_RAY_LOD) != 0;
}

void TraceFrameBuilder::add(const TraceBlock& block) {
    if (m_ray_type != "all" && block.ray_type != m_ray_type) return;
    if (!m_have_dispatch || block.dispatch != m_dispatch) m_frame.emplace_back();
    m_have_dispatch = true;
    m_dispatch = block.dispatch;
    append_block_streams(m_frame.back(), block);
}

std::vector<timing::InstructionStreams> trace_frame(const std::string& path,
                                                    const std::string& ray_type) {
    TraceReader reader(path);
    TraceBlock block;
    TraceFrameBuilder builder(ray_type);
    while (reader.next(block)) builder.add(block);
    if (builder.frame().empty())
        throw std::invalid_argument("the trace '" + path + "' holds no '" + ray_type + "' rays");
    return std::move(builder.frame());
}

}  // namespace bvhsim::traces
