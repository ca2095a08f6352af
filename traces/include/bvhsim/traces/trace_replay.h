// Replay: re-executes every recorded instruction stream against the node memory image with
// the traversal's own loop and checks that it reproduces the recorded streams, counters and
// hits, reporting the first differences by block, ray and instruction index.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "bvhsim/traces/trace_reader.h"

namespace bvhsim::traces {

struct ReplayMismatch {
    uint32_t block = 0;
    uint32_t ray = 0;          ///< index within the block
    uint64_t instruction = 0;  ///< first differing instruction of the stream
    std::string what;
};

struct ReplayReport {
    uint64_t blocks = 0, rays = 0, instructions = 0, mismatched_rays = 0;
    std::vector<ReplayMismatch> mismatches;  ///< the first 20
    bool ok() const { return mismatched_rays == 0; }
};

/// Replays every block of `reader` against `image` (whose fingerprint must match the
/// trace's: checked), calling `on_block` with each verified block (for the timing model).
ReplayReport replay_trace(TraceReader& reader, std::span<const uint32_t> image,
                          const std::function<void(const TraceBlock&)>& on_block = {},
                          unsigned threads = 0);

/// Throws TraceError unless `image` is the one the trace was recorded on.
void check_fingerprint(const TraceReader& reader, std::span<const uint32_t> image);

/// Whether any of `rays` applies the coverage LOD policy (LOD on, policy word coverage), whose
/// replay needs the coverage table (docs/lod_policies.md §6).
bool rays_read_coverage(std::span<const BvhTraversalRay> rays);

/// The coverage table for replaying rays on `image`. A trace stores neither the table nor where
/// the image's nodes end, so the table is computed from the image (bvh::coverage_table) over
/// every whole 64 B slot: each node's entry is the one the recording read, and the words of the
/// slots past the nodes (a box16 image's range records) are 0 and never read.
std::vector<uint32_t> replay_coverage_table(std::span<const uint32_t> image, unsigned threads);

}  // namespace bvhsim::traces
