// trace_frame.h: a trace's blocks as the timing model's frame: one streams object per
// dispatch, in trace order, each ray's range read (if any) after its stream (FORMAT.md).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "bvhsim/timing/instruction_streams.h"
#include "bvhsim/traces/trace_reader.h"

namespace bvhsim::traces {

/// Appends a trace block's streams, each ray's range read (if any) after its stream.
void append_block_streams(timing::InstructionStreams& streams, const TraceBlock& block);

/// Adds a trace's blocks of rays of `ray_type` ("all": every block) to a frame.
class TraceFrameBuilder {
  public:
    explicit TraceFrameBuilder(std::string ray_type) : m_ray_type(std::move(ray_type)) {}
    void add(const TraceBlock& block);
    std::vector<timing::InstructionStreams>& frame() { return m_frame; }

  private:
    std::string m_ray_type;
    std::vector<timing::InstructionStreams> m_frame;
    bool m_have_dispatch = false;
    uint32_t m_dispatch = 0;
};

/// A trace file's frame (TraceFrameBuilder over every block). Throws std::invalid_argument
/// when no block matches.
std::vector<timing::InstructionStreams> trace_frame(const std::string& path,
                                                    const std::string& ray_type);

}  // namespace bvhsim::traces
