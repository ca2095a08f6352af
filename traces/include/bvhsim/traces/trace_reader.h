// Reads a trace (traces/FORMAT.md) as a stream, one verified block at a time, so memory stays
// bounded by the largest block whatever the trace's size. Every failure is a TraceError with
// a one-line reason naming the file, the part and its byte offset.
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bvh_traverse.h"
#include "bvhsim/traces/trace_format.h"

namespace bvhsim::traces {

struct TraceBlock {
    uint32_t batch = 0;
    /// The dispatch it belongs to (consecutive batches of one ray type and bounce; in a 1.x
    /// trace derived the same way from the blocks).
    uint32_t dispatch = 0;
    uint32_t bounce = 0;
    std::string ray_type;
    std::vector<BvhTraversalRay> rays;
    std::vector<BvhRayCounters> counters;
    std::vector<BvhTraversalHit> hits;
    std::vector<uint64_t> stream_offsets;  ///< rays + 1
    std::vector<uint32_t> stream_pointers;
    std::vector<RangeRead> range_reads;  ///< ascending ray index within the block (none in 1.x)
    uint64_t stored_bytes = 0;           ///< this block's size in the file
};

class TraceReader {
  public:
    /// Opens and verifies the header and the settings (and reads an embedded image).
    explicit TraceReader(const std::string& path);
    ~TraceReader();
    TraceReader(const TraceReader&) = delete;
    TraceReader& operator=(const TraceReader&) = delete;

    const TraceHeader& header() const { return header_; }
    const nlohmann::json& settings() const { return settings_; }
    /// The embedded node memory image, when the trace carries one.
    const std::optional<std::vector<uint32_t>>& image() const { return image_; }

    /// The next block, verified; false after the footer has verified (then totals() holds).
    bool next(TraceBlock& block);
    const TraceTotals& totals() const { return totals_; }
    uint64_t file_bytes() const { return file_bytes_; }

  private:
    std::vector<uint8_t> read_exactly(size_t size, const char* part);
    [[noreturn]] void fail(const std::string& what) const;
    void read_header();
    void read_footer(const std::vector<uint8_t>& first_four);
    void decode_payload(const std::vector<uint8_t>& raw, uint32_t rays, uint32_t instructions,
                        uint32_t range_reads, TraceBlock& block);

    std::string path_;
    std::FILE* file_ = nullptr;
    uint64_t offset_ = 0, file_bytes_ = 0;
    TraceHeader header_;
    nlohmann::json settings_;
    std::optional<std::vector<uint32_t>> image_;
    TraceTotals totals_, running_;
    bool finished_ = false;
    // 1.x traces: the dispatch index derived from runs of one ray type and bounce.
    uint32_t v1_dispatches_ = 0;
    std::string v1_last_type_;
    uint32_t v1_last_bounce_ = 0;
};

}  // namespace bvhsim::traces
