// The timing model's input: the node-pointer stream each ray issued (docs/traversal.md §1,
// isa_model/timing/README.md). The traversal produces exactly this; traces (traces/) carry it. The
// timing model only observes it and never computes an instruction's result (docs/architecture.md
// §2, timing/ row).
#pragma once

#include <cstdint>
#include <vector>

namespace bvhsim::timing {

/// The instruction stream of a batch of rays: ray i issued node_pointers[offsets[i] ..
/// offsets[i+1]) in order, one image_bvh_intersect_ray(_lod) per entry. A node pointer is
/// (byte_offset >> 3) | type (isa_model/core/bvh_node_pointer.h): type = ptr & 7 (0-3 triangle
/// node 64 B, 4 box16 64 B, 5 box32 128 B), byte offset from the BVH base = (ptr & ~7) << 3.
/// Type 7 (kRangeReadType) is not an instruction but a proxy hit's triangle-range read: a 64 B
/// memory access by that lane, with no ray accelerator operation.
inline constexpr uint32_t kRangeReadType = 7;
struct InstructionStreams {
    std::vector<uint64_t> offsets;  // rays + 1 entries, offsets[0] = 0
    std::vector<uint32_t> node_pointers;
    bool lod = false;           // the extended instruction (adds the LOD test's pipeline cycles
                                // on box nodes)
    uint64_t base_address = 0;  // byte address of node pointer 0 (for cache line mapping)
};

/// Number of rays in the batch (offsets.size() - 1, or 0 for an empty offsets vector).
uint64_t ray_count(const InstructionStreams& streams);

/// Throws std::invalid_argument naming the first defect: offsets empty, offsets[0] != 0,
/// offsets decreasing, offsets.back() != node_pointers.size(), or an address that overflows
/// 64 bits once base_address is added.
void validate_streams(const InstructionStreams& streams);

/// Builds streams from one vector of node pointers per ray (tests, examples, small tools).
InstructionStreams streams_from_rays(const std::vector<std::vector<uint32_t>>& per_ray,
                                     bool lod = false, uint64_t base_address = 0);

}  // namespace bvhsim::timing
