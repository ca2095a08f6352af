#include "bvhsim/traces/trace_replay.h"

#include <cstdio>
#include <cstring>

#include "bvhsim/bvh/bvh_image.h"
#include "bvhsim/bvh/coverage_table.h"
#include "bvhsim/scene/fingerprint.h"
#include "bvhsim/traversal/parallel_for.h"

namespace bvhsim::traces {
namespace {

std::string pointer_hex(uint32_t pointer) {
    char text[11];
    std::snprintf(text, sizeof text, "0x%08x", pointer);
    return text;
}

// Compares one ray's replay with its record; returns the first differing instruction index
// (or the stream length when only the counters or the hit differ) and what differed.
bool compare_ray(const TraceBlock& block, uint32_t i, const std::vector<uint32_t>& stream,
                 const BvhRayCounters& counters, const BvhTraversalHit& hit, ReplayMismatch& out) {
    const uint64_t begin = block.stream_offsets[i], length = block.stream_offsets[i + 1] - begin;
    for (uint64_t k = 0; k < std::min<uint64_t>(length, stream.size()); ++k) {
        if (stream[k] != block.stream_pointers[begin + k]) {
            out.instruction = k;
            out.what = "node pointer " + pointer_hex(stream[k]) + " replayed, " +
                       pointer_hex(block.stream_pointers[begin + k]) + " recorded";
            return false;
        }
    }
    out.instruction = std::min<uint64_t>(length, stream.size());
    if (stream.size() != length) {
        out.what = "stream of " + std::to_string(stream.size()) + " instructions replayed, " +
                   std::to_string(length) + " recorded";
        return false;
    }
    if (std::memcmp(&counters, &block.counters[i], sizeof counters) != 0) {
        out.what = "counters differ";
        return false;
    }
    // Bits, not values: replay must reproduce the record exactly, NaN and -0 included.
    if (std::memcmp(&hit, &block.hits[i], sizeof hit) !=
        0) {  // NOLINT(bugprone-suspicious-memory-comparison)
        out.what = "hit differs (t " + std::to_string(hit.t) + " replayed, " +
                   std::to_string(block.hits[i].t) + " recorded)";
        return false;
    }
    return true;
}

}  // namespace

void check_fingerprint(const TraceReader& reader, std::span<const uint32_t> image) {
    const uint64_t fingerprint = bvh::image_fingerprint(image);
    if (fingerprint != reader.header().fingerprint || image.size() != reader.header().image_words)
        throw TraceError("the trace was recorded on node image " +
                         scene::fingerprint_hex(reader.header().fingerprint) + " (" +
                         std::to_string(reader.header().image_words) + " words), not on " +
                         scene::fingerprint_hex(fingerprint) + " (" + std::to_string(image.size()) +
                         " words)");
}

bool rays_read_coverage(std::span<const BvhTraversalRay> rays) {
    for (const BvhTraversalRay& ray : rays)
        if ((ray.flags & BVH_RAY_LOD) && ((ray.flags >> BVH_RAY_POLICY_SHIFT) &
                                          BVH_LOD_POLICY_ID_MASK) == BVH_LOD_POLICY_COVERAGE)
            return true;
    return false;
}

std::vector<uint32_t> replay_coverage_table(std::span<const uint32_t> image, unsigned threads) {
    const uint64_t whole_slots = image.size_bytes() / 64 * 64;
    return bvh::coverage_table(image, whole_slots, static_cast<int>(threads));
}

ReplayReport replay_trace(TraceReader& reader, std::span<const uint32_t> image,
                          const std::function<void(const TraceBlock&)>& on_block,
                          unsigned threads) {
    check_fingerprint(reader, image);
    const BvhDescriptor desc = bvh_descriptor_decode(reader.header().tsharp);
    BvhNodeMemory memory{image.data(), image.size(), nullptr, 0};
    std::vector<uint32_t> coverage;  // built at the first block whose rays read it
    ReplayReport report;
    TraceBlock block;
    while (reader.next(block)) {
        if (coverage.empty() && rays_read_coverage(block.rays)) {
            coverage = replay_coverage_table(image, threads);
            memory.coverage = coverage.data();
            memory.coverage_word_count = coverage.size();
        }
        std::vector<ReplayMismatch> found(block.rays.size());
        std::vector<uint8_t> bad(block.rays.size(), 0);
        traversal::parallel_for(block.rays.size(), threads, 256, [&](size_t i) {
            BvhTraversalHit hit;
            BvhRayCounters counters;
            // The recorded length bounds the first pass; a longer replay shows as a mismatch.
            const uint32_t recorded =
                static_cast<uint32_t>(block.stream_offsets[i + 1] - block.stream_offsets[i]);
            std::vector<uint32_t> stream(recorded + 1);
            bvh_traverse(&memory, &desc, BVH_NODE_BOX32, &block.rays[i],
                         reader.header().model_options, reader.header().stack_limit, stream.data(),
                         static_cast<uint32_t>(stream.size()), &hit, &counters);
            stream.resize(std::min<size_t>(stream.size(), counters.iterations));
            found[i].block = static_cast<uint32_t>(report.blocks);
            found[i].ray = static_cast<uint32_t>(i);
            bad[i] = !compare_ray(block, static_cast<uint32_t>(i), stream, counters, hit, found[i]);
        });
        for (size_t i = 0; i < block.rays.size(); ++i) {
            if (!bad[i]) continue;
            ++report.mismatched_rays;
            if (report.mismatches.size() < 20) report.mismatches.push_back(found[i]);
        }
        if (on_block) on_block(block);
        report.blocks += 1;
        report.rays += block.rays.size();
        report.instructions += block.stream_pointers.size();
    }
    return report;
}

}  // namespace bvhsim::traces
