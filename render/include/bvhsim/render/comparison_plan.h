// comparison_plan.h: the renders a comparison of a LOD render with the exact one needs (exact,
// LOD, noise floor, and with --reference-spp the reference, the other seeds' repetitions and the
// LOD bias render), in the order they are made, which of them consecutive comparisons share, and
// the progress count. `bvhsim render` plans one comparison, `bvhsim sweep` one per cell; both
// execute the plan with render/comparison_run.h (docs/cli.md §1, §4).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "bvhsim/render/reference_render.h"
#include "bvhsim/render/render_settings.h"

namespace bvhsim::render {

enum class PlannedKind {
    kExact,             ///< the exact render (T = 0), timed, with the sensitivity band
    kLod,               ///< the LOD render, timed, with the sensitivity band
    kNoiseFloor,        ///< the exact render under the noise-floor seed, timed without the band
    kReference,         ///< the converged reference, from the cache or rendered (untimed)
    kExactRepetitions,  ///< the exact render under seeds 2 .. K (untimed)
    kLodRepetitions,    ///< the LOD render under seeds 2 .. K (untimed)
    kLodBias,           ///< the LOD render at --bias-spp samples (untimed)
};

/// The kind's name ("exact", "lod", "noise_floor", "reference", "exact_repetitions",
/// "lod_repetitions", "lod_bias").
const char* planned_kind_name(PlannedKind kind);

/// The progress labels of a comparison's renders (repetitions add " seed N").
struct ComparisonLabels {
    std::string exact = "exact";
    std::string lod = "lod";
    std::string noise = "noise floor";
    std::string reference = "reference";
    std::string bias = "lod bias";
};

/// One comparison asked for: a LOD render and what it may share with the one before.
struct ComparisonRequest {
    RenderSettings lod;  ///< the LOD render's settings
    /// The shadow cone of the exact renders; unset: the LOD render's. A sweep's batch shares its
    /// exact renders across the cones of its path-tracing cells (the grid's --shadow-cone).
    std::optional<ShadowCone> exact_shadow_cone;
    /// A request whose `batch` equals the one before's shares its exact render, noise floor and
    /// exact repetitions; whose `group` equals it shares the reference, and the LOD bias render
    /// of an earlier request of the group with the same angle, policy and shadow cone.
    std::string batch, group;
    ComparisonLabels labels;
};

enum class PlanLayout {
    /// One comparison on its own (`bvhsim render`): exact, LOD and noise floor first, then the
    /// reference, the repetitions and the bias render, which is not cached.
    kAlone,
    /// The cells of a grid (`bvhsim sweep`): the shared renders as their group or batch begins,
    /// then the cell's own bias render (cached: cells run apart share it), LOD render and
    /// repetitions.
    kGrid,
};

struct PlannedRender {
    PlannedKind kind = PlannedKind::kLod;
    /// What is rendered: repetitions start from these settings (repetition_seed), the
    /// reference's spp and seed come from ReferenceOptions, the bias render has --bias-spp.
    RenderSettings settings;
    std::string label;
    size_t comparison = 0;   ///< the first comparison that uses it
    double done_before = 0;  ///< progress units of the renders before it
    int units = 1;           ///< its progress units: 1, or K - 1 repetitions
    bool cached = false;     ///< read from the cache when there, else stored (reference, bias)
};

/// The renders one comparison uses, as indices into ComparisonPlan::renders.
struct PlannedComparison {
    size_t exact = 0, lod = 0, noise = 0;
    std::optional<size_t> reference, exact_more, lod_more, bias;
    /// The renders this comparison is the first to use: [first, end), made before it is
    /// complete (the renders of comparison i come after those of i - 1).
    size_t first = 0, end = 0;
};

struct ComparisonPlan {
    std::vector<PlannedRender> renders;
    std::vector<PlannedComparison> comparisons;
    double total = 0;  ///< progress units of all renders

    /// Per render, the last comparison that uses it: once that one is complete, it can go.
    std::vector<size_t> last_uses() const;
};

/// The plan of `requests` in order: which renders they need and share, with `reference` (its
/// spp, seeds and bias spp) deciding the reference, repetitions and bias render.
ComparisonPlan plan_comparisons(const std::vector<ComparisonRequest>& requests,
                                const ReferenceOptions& reference, PlanLayout layout);

}  // namespace bvhsim::render
