// The AO renderer (the paper's AO experiments, its Fig. 6-8; docs/traversal.md §2-3).
#include <algorithm>
#include <utility>

#include "bvhsim/render/ray_tracer.h"
#include "bvhsim/render/renderers.h"
#include "bvhsim/traversal/parallel_for.h"
#include "bvhsim/traversal/ray_batches.h"
#include "bvhsim/traversal/ray_cone.h"
#include "frame_render.h"
#include "tile_timing.h"

namespace bvhsim::render {
RenderResult render_ao_frame(const RenderContext& context, const RenderSettings& settings,
                             const ProgressFn& progress, const traversal::DensityPlan* tiles) {
    FrameRender frame(context, settings, tiles);
    RayTracer& tracer = frame.tracer();
    const size_t pixel_count = frame.pixel_count();
    std::vector<double> sum(pixel_count, 0.0);
    const traversal::RayCone cone =
        traversal::ao_cone(settings.policy.angle_degrees, settings.ao_width);
    const float offset = settings.origin_offset * context.scene_size;
    const auto k = static_cast<size_t>(settings.ao_rays);

    // Both passes go in pieces of frame.piece_pixels() pixels (a tile frame's are large: memory
    // holds one piece's rays); the pieces of a pass are one dispatch.
    const size_t piece = frame.piece_pixels();

    // Pass 1, one dispatch: the camera rays of every sample (their hits kept for pass 2).
    std::vector<uint32_t> camera_pixels(pixel_count);
    for (size_t i = 0; i < pixel_count; ++i) camera_pixels[i] = static_cast<uint32_t>(i);
    std::vector<BvhTraversalHit> camera_hits(pixel_count * static_cast<size_t>(settings.spp));
    for (int s = 0; s < settings.spp; ++s) {
        for (size_t first = 0; first < pixel_count; first += piece) {
            const size_t count = std::min(piece, pixel_count - first);
            const auto& hits =
                tracer
                    .trace(frame.camera_rays(s, first, count),
                           std::span(camera_pixels).subspan(first, count), RayType::kCamera, 0)
                    .hits;
            std::copy(hits.begin(), hits.end(), camera_hits.begin() + pixel_count * s + first);
        }
        if (progress) progress(s + 1, settings.spp);
    }

    // Pass 2, one dispatch: the AO rays of every sample.
    std::vector<BvhTraversalRay> ao(std::min(piece, pixel_count) * k);
    std::vector<uint32_t> ao_pixels(ao.size());
    std::vector<uint8_t> has_point(std::min(piece, pixel_count));
    for (int s = 0; s < settings.spp; ++s) {
        for (size_t first = 0; first < pixel_count; first += piece) {
            const size_t count = std::min(piece, pixel_count - first);
            const auto camera = frame.camera_rays(s, first, count);
            const BvhTraversalHit* hits = camera_hits.data() + pixel_count * s + first;
            // AO rays from each camera hit, in pixel order (rays of missed pixels are
            // compacted).
            traversal::parallel_for(count, context.threads, 256, [&](size_t i) {
                const traversal::SurfacePoint p =
                    traversal::surface_point(*context.scene, *context.image, camera[i], hits[i]);
                has_point[i] = p.valid;
                if (!p.valid) return;
                const traversal::RandomKey key{settings.seed, frame.key_pixel(first + i),
                                               static_cast<uint32_t>(s), 1};
                for (size_t r = 0; r < k; ++r)
                    ao[i * k + r] = traversal::ao_ray(p, key, static_cast<int>(r), offset,
                                                      settings.ao_length, cone);
            });
            // Compacted in place (no second copy of the rays).
            size_t used = 0;
            for (size_t i = 0; i < count; ++i) {
                if (!has_point[i]) continue;
                for (size_t r = 0; r < k; ++r) {
                    ao[used] = ao[i * k + r];
                    ao_pixels[used++] = static_cast<uint32_t>(first + i);
                }
            }
            const auto& ao_hits = tracer
                                      .trace(std::span(ao).first(used),
                                             std::span(ao_pixels).first(used), RayType::kAo, 1)
                                      .hits;
            size_t next = 0;
            for (size_t i = 0; i < count; ++i) {
                if (!has_point[i]) {
                    sum[first + i] += 1.0;
                    continue;
                }
                size_t open = 0;
                for (size_t r = 0; r < k; ++r) open += ao_hits[next++].kind == BVH_HIT_NONE;
                sum[first + i] += static_cast<double>(open) / static_cast<double>(k);
            }
        }
    }
    Image image = frame.blank_image();
    for (size_t i = 0; i < pixel_count; ++i)
        image.pixels[i] = glm::vec3(static_cast<float>(sum[i] / settings.spp));
    return frame.finish(std::move(image));
}

RenderResult render_ao(const RenderContext& context, const RenderSettings& settings,
                       const ProgressFn& progress) {
    return render_ao_frame(context, settings, progress, nullptr);
}

RenderResult render_pt(const RenderContext& context, const RenderSettings& settings,
                       const ProgressFn& progress) {
    return render_pt_frame(context, settings, progress, nullptr);
}

RenderResult render(const RenderContext& context, const RenderSettings& settings,
                    const ProgressFn& progress) {
    check_settings(settings);
    return render_timed_at_density(context, settings, progress);
}

}  // namespace bvhsim::render
