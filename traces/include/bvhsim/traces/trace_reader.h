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

    const TraceHeader& header() const { return m_header; }
    const nlohmann::json& settings() const { return m_settings; }
    /// The embedded node memory image, when the trace carries one.
    const std::optional<std::vector<uint32_t>>& image() const { return m_image; }

    /// The next block, verified; false after the footer has verified (then totals() holds).
    bool next(TraceBlock& block);
    const TraceTotals& totals() const { return m_totals; }
    uint64_t file_bytes() const { return m_file_bytes; }

  private:
    std::vector<uint8_t> read_exactly(size_t size, const char* part);
    [[noreturn]] void fail(const std::string& what) const;
    void read_header();
    void read_footer(const std::vector<uint8_t>& first_four);
    void decode_payload(const std::vector<uint8_t>& raw, uint32_t rays, uint32_t instructions,
                        uint32_t range_reads, TraceBlock& block);

    std::string m_path;
    std::FILE* m_file = nullptr;
    uint64_t m_offset = 0, m_file_bytes = 0;
    TraceHeader m_header;
    nlohmann::json m_settings;
    std::optional<std::vector<uint32_t>> m_image;
    TraceTotals m_totals, m_running;
    bool m_finished = false;
    // 1.x traces: the dispatch index derived from runs of one ray type and bounce.
    uint32_t m_v1_dispatches = 0;
    std::string m_v1_last_type;
    uint32_t m_v1_last_bounce = 0;
};

}  // namespace bvhsim::traces
