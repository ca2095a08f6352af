// Writes a trace (traces/FORMAT.md) as a stream: one block per traced batch (split at 65 536
// rays), to FILE.partial, renamed to FILE by finish(). A writer destroyed before finish()
// removes its partial file, as does SIGINT/SIGTERM (output::PartialFile), so no half-written
// trace is left behind.
#pragma once

#include <memory>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "bvhsim/stats/output_file.h"
#include "bvhsim/traces/trace_format.h"
#include "bvhsim/traversal/traversal_backend.h"

namespace bvhsim::traces {

struct TraceSettings {
    std::span<const uint32_t> image;  ///< the node memory image the rays were traced on
    bool embed_image = false;         ///< store it in the trace (replay without the scene)
    traversal::TraversalOptions options;
    nlohmann::json settings = nlohmann::json::object();  ///< scene, ray and LOD settings, ...
};

class TraceWriter {
  public:
    TraceWriter(std::string path, const TraceSettings& settings);
    ~TraceWriter();
    TraceWriter(const TraceWriter&) = delete;
    TraceWriter& operator=(const TraceWriter&) = delete;

    /// One traced batch; `result` must hold its streams (options.record_streams).
    /// `range_reads` (ray indices within the batch, ascending) are its rays' range reads.
    /// Consecutive batches of one ray type and bounce form one dispatch.
    void write_batch(std::string_view ray_type, uint32_t bounce,
                     std::span<const BvhTraversalRay> rays,
                     const traversal::TraversalResult& result,
                     std::span<const RangeRead> range_reads = {});
    /// Writes the footer and moves the file into place.
    void finish();

    const TraceTotals& totals() const { return m_totals; }
    uint64_t bytes_written() const { return m_bytes; }

  private:
    void write(const void* data, size_t size);
    void write_preamble(const TraceSettings& settings);
    void write_block(std::string_view ray_type, uint32_t bounce,
                     std::span<const BvhTraversalRay> rays,
                     const traversal::TraversalResult& result, size_t first, size_t count,
                     std::span<const RangeRead> range_reads);

    std::string m_path;
    std::unique_ptr<output::PartialFile> m_file;
    TraceTotals m_totals;
    uint32_t m_batches = 0;
    uint32_t m_dispatches = 0;  // dispatches started
    std::string m_last_type;
    uint32_t m_last_bounce = 0;
    uint64_t m_bytes = 0;
};

}  // namespace bvhsim::traces
