// reference_render.h: the converged reference of `bvhsim render` and `bvhsim sweep`
// (--reference-spp, --reference-seed, --bias-spp, --seeds, --cache-dir): the exact renderer at
// many samples under its own seed, read from the cache when an identical one was rendered
// before, and the extra renders whose errors against it give intervals and the LOD bias.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bvhsim/render/reference_report.h"
#include "cli_args.h"
#include "render_session.h"

namespace bvhsim::cli {

struct ReferenceOptions {
    int spp = 0;  ///< 0: no reference
    uint32_t seed = render::kDefaultReferenceSeed;
    int bias_spp = 0;  ///< 0: no lod_bias render
    int seeds = 1;     ///< K: exact and LOD renders under seeds seed .. seed + K - 1
    std::string cache_dir = "out/cache";
    bool enabled() const { return spp > 0; }
};

void add_reference_options(OptionParser& options);

/// Reads and checks the options against the render settings (a reference seed that equals
/// a render seed or the noise-floor seed is a UsageError, as are --bias-spp or --seeds
/// without --reference-spp).
ReferenceOptions reference_options_from(const OptionParser& options,
                                        const render::RenderSettings& settings);

/// The render seed of repetition i (0: the main render).
inline uint32_t repetition_seed(uint32_t seed, int i) {
    return seed + static_cast<uint32_t>(i);
}

/// What the reference's key is computed from: the scene's and BVH's fingerprints, the camera,
/// every setting that changes an exact render, N and the seed, as canonical JSON text.
std::string reference_key_text(const RenderSession& session, const render::RenderSettings& exact,
                               const ReferenceOptions& options);

struct Reference {
    render::Image image;
    render::ReferenceInfo info;
};

/// The reference for these exact settings: from the cache when a complete, intact copy is
/// there, else rendered (timing off) and stored.
Reference obtain_reference(const RenderSession& session, const render::RenderSettings& exact,
                           const ReferenceOptions& options, ProgressBar& bar,
                           const std::string& label, double done_before, double total);

/// What a LOD bias render's cache key is computed from: the fingerprints and camera as for
/// the reference, and every setting of the LOD render at M = --bias-spp samples.
std::string lod_bias_key_text(const RenderSession& session, const render::RenderSettings& bias);

/// The LOD render at --bias-spp samples for these LOD settings (untimed): from the cache when
/// a complete, intact copy is there, else rendered and stored; `key` is set to its cache key.
/// Only its image is used (the lod_bias errors), so a sweep whose cells run apart renders it
/// once.
render::Image obtain_lod_bias(const RenderSession& session, const render::RenderSettings& lod,
                              const ReferenceOptions& options, ProgressBar& bar,
                              const std::string& label, double done_before, double total,
                              std::string& key);

/// A render without the timing model or batch observer (references, repetitions, bias).
render::RenderResult render_untimed(const RenderSession& session,
                                    const render::RenderSettings& settings, ProgressBar& bar,
                                    const std::string& label, double done_before, double total);

/// Renders of the exact or LOD settings under seeds 1 .. K - 1 (repetition_seed), untimed.
std::vector<render::RenderResult> render_repetitions(const RenderSession& session,
                                                     const render::RenderSettings& settings,
                                                     int seeds, ProgressBar& bar,
                                                     const std::string& label, double& done,
                                                     double total);

/// The report's inputs: reference, [main, repetitions...] of exact and LOD, optional bias.
render::ReferenceInputs reference_inputs(const Reference& reference, render::RenderMode mode,
                                         const render::RenderResult& exact,
                                         const std::vector<render::RenderResult>& exact_more,
                                         const render::RenderResult& lod,
                                         const std::vector<render::RenderResult>& lod_more,
                                         const render::Image* bias, int bias_spp);

}  // namespace bvhsim::cli
