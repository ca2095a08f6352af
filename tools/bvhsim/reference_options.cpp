#include "reference_options.h"

#include "bvhsim/render/render_report.h"

namespace bvhsim::cli {
void add_reference_options(OptionParser& options) {
    options
        .value("reference-spp", "N",
               "render a converged reference (exact, N spp, its own seed) and report errors "
               "against it (0 = none)",
               "0")
        .value("reference-seed", "N", "seed of the reference render",
               std::to_string(render::kDefaultReferenceSeed))
        .value("bias-spp", "M", "also render LOD at M spp against the reference (lod_bias)", "0")
        .value("seeds", "K", "repeat exact and LOD under K seeds for 95 % intervals", "1")
        .value("cache-dir", "DIR", "where references are cached by content key", "out/cache");
}

ReferenceOptions reference_options_from(const OptionParser& options,
                                        const render::RenderSettings& settings) {
    ReferenceOptions out;
    out.spp = static_cast<int>(options.get_int_in("reference-spp", 0, 65536));
    out.seed = static_cast<uint32_t>(options.get_int_in("reference-seed", 0, 0xffffffffLL));
    out.bias_spp = static_cast<int>(options.get_int_in("bias-spp", 0, 65536));
    out.seeds = static_cast<int>(options.get_int_in("seeds", 1, 64));
    out.cache_dir = options.get("cache-dir");
    if (out.cache_dir.empty()) throw UsageError("--cache-dir must not be empty");
    if (!out.enabled() && (out.bias_spp > 0 || out.seeds > 1))
        throw UsageError("--bias-spp and --seeds need --reference-spp");
    if (!out.enabled()) return out;
    if (out.seed == render::noise_floor_seed(settings.seed))
        throw UsageError("--reference-seed equals the noise floor's seed; choose another");
    for (int i = 0; i < out.seeds; ++i)
        if (out.seed == repetition_seed(settings.seed, i))
            throw UsageError(
                "--reference-seed must differ from the render seeds (--seed .. "
                "--seed + K - 1)");
    return out;
}

}  // namespace bvhsim::cli
