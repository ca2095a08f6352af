// reference_options.h: the options of the converged reference of `bvhsim render` and
// `bvhsim sweep` (--reference-spp, --reference-seed, --bias-spp, --seeds, --cache-dir), read
// into render::ReferenceOptions (bvhsim/render/reference_render.h).
#pragma once

#include "bvhsim/render/reference_render.h"
#include "cli_args.h"

namespace bvhsim::cli {

using render::ReferenceOptions;
using render::repetition_seed;

void add_reference_options(OptionParser& options);

/// Reads and checks the options against the render settings (a reference seed that equals
/// a render seed or the noise-floor seed is a UsageError, as are --bias-spp or --seeds
/// without --reference-spp).
ReferenceOptions reference_options_from(const OptionParser& options,
                                        const render::RenderSettings& settings);

}  // namespace bvhsim::cli
