// reference_render.h: the converged reference of a render and of a sweep's cells: the exact
// renderer at many samples under its own seed, read from the cache when an identical one was
// rendered before, and the extra renders whose errors against it give intervals and the LOD
// bias (docs/cli.md: --reference-spp, --reference-seed, --bias-spp, --seeds, --cache-dir).
#pragma once

#include <string>
#include <vector>

#include "bvhsim/render/progress.h"
#include "bvhsim/render/reference_report.h"
#include "bvhsim/render/render_session.h"

namespace bvhsim::render {

struct ReferenceOptions {
    int spp = 0;  ///< 0: no reference
    uint32_t seed = kDefaultReferenceSeed;
    int bias_spp = 0;  ///< 0: no lod_bias render
    int seeds = 1;     ///< K: exact and LOD renders under seeds seed .. seed + K - 1
    std::string cache_dir = "out/cache";
    bool enabled() const { return spp > 0; }
};

/// The render seed of repetition i (0: the main render).
inline uint32_t repetition_seed(uint32_t seed, int i) {
    return seed + static_cast<uint32_t>(i);
}

/// What the reference's key is computed from: the scene's and BVH's fingerprints, the camera,
/// every setting that changes an exact render, N and the seed, as canonical JSON text.
std::string reference_key_text(const RenderSession& session, const RenderSettings& exact,
                               const ReferenceOptions& options);

struct Reference {
    Image image;
    ReferenceInfo info;
};

/// The reference for these exact settings: from the cache when a complete, intact copy is
/// there, else rendered (timing off) and stored.
Reference obtain_reference(const RenderSession& session, const RenderSettings& exact,
                           const ReferenceOptions& options, Progress& progress,
                           const std::string& label, double done_before, double total);

/// What a LOD bias render's cache key is computed from: the fingerprints and camera as for
/// the reference, and every setting of the LOD render at M = --bias-spp samples.
std::string lod_bias_key_text(const RenderSession& session, const RenderSettings& bias);

/// The LOD render at --bias-spp samples for these LOD settings (untimed): from the cache when
/// a complete, intact copy is there, else rendered and stored; `key` is set to its cache key.
/// Only its image is used (the lod_bias errors), so a sweep whose cells run apart renders it
/// once.
Image obtain_lod_bias(const RenderSession& session, const RenderSettings& lod,
                      const ReferenceOptions& options, Progress& progress, const std::string& label,
                      double done_before, double total, std::string& key);

/// A render without the timing model or batch observer (references, repetitions, bias).
RenderResult render_untimed(const RenderSession& session, const RenderSettings& settings,
                            Progress& progress, const std::string& label, double done_before,
                            double total);

/// Renders of the exact or LOD settings under seeds 1 .. K - 1 (repetition_seed), untimed.
std::vector<RenderResult> render_repetitions(const RenderSession& session,
                                             const RenderSettings& settings, int seeds,
                                             Progress& progress, const std::string& label,
                                             double& done, double total);

/// The report's inputs: reference, [main, repetitions...] of exact and LOD, optional bias.
ReferenceInputs reference_inputs(const Reference& reference, RenderMode mode,
                                 const RenderResult& exact,
                                 const std::vector<RenderResult>& exact_more,
                                 const RenderResult& lod, const std::vector<RenderResult>& lod_more,
                                 const Image* bias, int bias_spp);

}  // namespace bvhsim::render
