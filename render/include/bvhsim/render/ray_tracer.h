// ray_tracer.h: one wavefront step: hand a ray batch to the traversal backend, time it, and
// book its cost per ray type and bounce and per pixel (for the heatmaps).
//
// With the timing model on, the batches of one pass (a ray type and bounce) that arrive one
// after another form one dispatch, and the dispatches of a render form one frame on one warm
// cache hierarchy (timing::FrameSimulator): the renderers trace pass by pass, every sample of
// a pass before the next pass, as a wavefront renderer dispatches a frame.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "bvhsim/render/heatmap.h"
#include "bvhsim/render/ray_stats.h"
#include "bvhsim/render/render_settings.h"
#include "bvhsim/timing/simulate.h"
#include "bvhsim/traversal/traversal_backend.h"

namespace bvhsim::render {

/// Whether the renderers shade the hits of this ray type (camera and bounce rays); a shaded
/// proxy hit reads its triangle range (traversal::proxy_range).
bool shades_hits(RayType type);
/// The range read of a proxy hit, as a stream entry of type timing::kRangeReadType: a box32
/// child's bytes 112..119 lie in its second 64 B; a box16 child's range record is in the table
/// at byte `range_table_offset` (bvh::BvhImage); a triangle child is its own range.
uint32_t range_read_pointer(const BvhTraversalHit& hit, uint64_t range_table_offset = 0);

class RayTracer {
  public:
    /// `frame_rays`: the frame's rays per pass at one ray per pixel sample (width * height *
    /// spp), which sizes the GPU under gpu.scale "auto".
    RayTracer(const RenderContext& context, RenderCost& cost, PixelCounters& pixels,
              uint64_t frame_rays);
    ~RayTracer();

    /// Traces `rays`; ray i belongs to pixel `pixel_of[i]`. The result stays valid until the
    /// next call.
    const traversal::TraversalResult& trace(std::span<const BvhTraversalRay> rays,
                                            std::span<const uint32_t> pixel_of, RayType type,
                                            int bounce);
    /// Books proxy triangle-range reads (docs/traversal.md §2-3: one extra 128 B fetch each).
    void add_range_fetches(RayType type, int bounce, uint64_t count);
    /// Ends the frame: times its last dispatch and returns the frame's report (nullopt with
    /// the timing model off).
    std::optional<timing::TimingReport> finish();
    /// After finish(): the frame's total cycles under each sensitivity variant of the context.
    std::vector<uint64_t> sensitivity_cycles() const;
    RenderCost& cost() { return m_cost; }
    /// A tile frame (tile_timing.h): the rays of pixels p with warm[p] set only warm the
    /// timing model's caches (timing::FrameSimulator::warm); the others are timed. Its rays
    /// are traced once, recording their streams, in pieces (only its cycles are reported, not
    /// its traversal times; the batch observer is not called).
    void set_tile_frame(std::span<const uint8_t> warm) {
        m_warm = warm;
        m_one_pass = true;
    }

  private:
    void trace_tiles(const traversal::NodeImageView& view, std::span<const BvhTraversalRay> rays,
                     std::span<const uint32_t> pixel_of, RayType type, int bounce);
    void observe(const traversal::NodeImageView& view, std::span<const BvhTraversalRay> rays,
                 std::span<const uint32_t> pixel_of, RayType type, int bounce);
    void open_dispatch(std::span<const BvhTraversalRay> rays, RayType type, int bounce);
    void feed_streams(RayType type, std::span<const uint32_t> pixel_of);
    void feed(std::span<const uint64_t> offsets, std::span<const uint32_t> pointers,
              std::span<const uint32_t> pixel_of);
    void flush_warm();
    void end_dispatch();
    void add_range_reads();

    const RenderContext& m_context;
    RenderCost& m_cost;
    PixelCounters& m_pixels;
    traversal::TraversalResult m_result;
    traversal::TraversalResult m_streams;
    std::vector<uint64_t> m_model_offsets;  // m_streams' streams with the range reads
    std::vector<uint32_t> m_model_pointers;
    std::unique_ptr<timing::FrameSimulator> m_frame;
    std::vector<std::unique_ptr<timing::FrameSimulator>> m_variants;  // fed the same streams
    std::optional<std::pair<RayType, int>> m_dispatch;                // the open dispatch's pass
    std::span<const uint8_t> m_warm;  // by pixel: warm-up only (empty: every ray timed)
    bool m_one_pass = false;          // a tile frame: one recording pass, in pieces
    std::shared_ptr<const timing::WarmLines> m_pending_warm;  // warm-up lines not yet given
};

}  // namespace bvhsim::render
