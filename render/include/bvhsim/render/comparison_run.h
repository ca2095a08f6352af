// comparison_run.h: makes the renders of a comparison plan (render/comparison_plan.h) in its
// order, on the session each comparison asks for, and hands every comparison its renders once
// they are all made, as the report writer reads them (render/render_report.h). A render
// shared by several comparisons is made once and kept until the last of them is complete.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "bvhsim/render/comparison_plan.h"
#include "bvhsim/render/progress.h"
#include "bvhsim/render/reference_render.h"
#include "bvhsim/render/render_report.h"
#include "bvhsim/render/render_session.h"

namespace bvhsim::render {

/// The renders of one comparison, valid while the `compared` callback runs.
struct ComparisonRenders {
    const RenderSettings* settings = nullptr;  ///< of the LOD render
    const RenderResult* exact = nullptr;
    const RenderResult* lod = nullptr;
    const RenderResult* noise = nullptr;
    uint32_t noise_seed = 0;
    const Reference* reference = nullptr;  ///< with --reference-spp
    /// With a reference: its inputs to the report (the seeds' images and the bias image).
    ReferenceInputs reference_inputs;
    std::string bias_key;  ///< the cache key of a cached bias render, else empty
};

struct ComparisonCallbacks {
    /// Before the renders comparison `i` is the first to use: the session to make them in
    /// (it may point the scene or view elsewhere, or throw to stop).
    std::function<const RenderSession&(size_t i)> session_for;
    /// Once every render of comparison `i` is made.
    std::function<void(size_t i, const ComparisonRenders& renders)> compared;
};

/// Makes the plan's renders in order, reporting each to `progress` (`plan.total` units), and
/// calls back per comparison. An exact render or reference that is black throws
/// BlackImageError before the renders after it.
void run_comparisons(const ComparisonPlan& plan, const ReferenceOptions& reference,
                     Progress& progress, const ComparisonCallbacks& callbacks);

/// The comparison for the report, each field named: `scene` as given, the session's triangles,
/// backend, node formats, view, sensitivity variants, sampler and lights, and the renders.
RenderComparison comparison_of(const RenderSession& session, const std::string& scene,
                               const ComparisonRenders& renders);

}  // namespace bvhsim::render
