// timing_streams.h: traced batches as the timing model's input (bvhsim/timing/
// instruction_streams.h): each ray's node pointers in issue order, one dispatch's rays after
// another's.
#pragma once

#include <cstdint>
#include <span>

#include "bvh_traverse.h"
#include "bvhsim/timing/instruction_streams.h"

namespace bvhsim::traversal {

/// Appends a batch's streams (TraversalResult::stream_offsets / stream_pointers of `rays`);
/// `streams.lod` becomes true when any ray issues the extended instruction.
void append_streams(timing::InstructionStreams& streams, std::span<const BvhTraversalRay> rays,
                    std::span<const uint64_t> offsets, std::span<const uint32_t> pointers);

}  // namespace bvhsim::traversal
