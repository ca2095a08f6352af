#include "bvhsim/render/comparison_run.h"

#include <optional>

#include "bvhsim/bvh/node_format.h"
#include "bvhsim/render/phase_clock.h"

namespace bvhsim::render {
namespace {

// What a planned render left: a render, repetitions, a reference or a bias image.
struct Made {
    std::optional<RenderResult> result;
    std::vector<RenderResult> repetitions;
    std::optional<Reference> reference;
    std::optional<Image> bias;
    std::string bias_key;
};

Phase phase_of(PlannedKind kind) {
    switch (kind) {
        case PlannedKind::kReference:
            return Phase::kReferences;
        case PlannedKind::kExact:
        case PlannedKind::kNoiseFloor:
        case PlannedKind::kExactRepetitions:
            return Phase::kExactRenders;
        case PlannedKind::kLodBias:
            return Phase::kLodBias;
        case PlannedKind::kLod:
        case PlannedKind::kLodRepetitions:
            break;
    }
    return Phase::kLodRenders;
}

class RenderMaker {
  public:
    RenderMaker(const ReferenceOptions& reference, Progress& progress, double total)
        : m_ro(reference), m_progress(progress), m_total(total) {}

    Made make(const PlannedRender& r, const RenderSession& session) const {
        const PhaseTimer phase(phase_of(r.kind));
        Made out;
        switch (r.kind) {
            case PlannedKind::kExact:
            case PlannedKind::kLod:
            case PlannedKind::kNoiseFloor: {
                // The noise floor's cycles are never compared: no sensitivity band for it.
                const bool band = r.kind != PlannedKind::kNoiseFloor;
                out.result = render_with_progress(session, r.settings, m_progress, r.label,
                                                  r.done_before, m_total, band);
                // A black exact image stops here, before the renders after it.
                if (r.kind == PlannedKind::kExact) require_lit(out.result->image, "exact");
                break;
            }
            case PlannedKind::kReference:
                out.reference = obtain_reference(session, r.settings, m_ro, m_progress, r.label,
                                                 r.done_before, m_total);
                require_lit(out.reference->image, "reference");
                break;
            case PlannedKind::kExactRepetitions:
            case PlannedKind::kLodRepetitions: {
                double done = r.done_before;
                out.repetitions = render_repetitions(session, r.settings, m_ro.seeds, m_progress,
                                                     r.label, done, m_total);
                break;
            }
            case PlannedKind::kLodBias:
                out.bias = r.cached ? obtain_lod_bias(session, r.settings, m_ro, m_progress,
                                                      r.label, r.done_before, m_total, out.bias_key)
                                    : render_untimed(session, r.settings, m_progress, r.label,
                                                     r.done_before, m_total)
                                          .image;
                break;
        }
        return out;
    }

  private:
    const ReferenceOptions& m_ro;
    Progress& m_progress;
    double m_total;
};

ComparisonRenders renders_of(const ComparisonPlan& plan, const PlannedComparison& c,
                             const std::vector<Made>& made, const ReferenceOptions& ro) {
    static const std::vector<RenderResult> no_repetitions;
    ComparisonRenders out;
    out.settings = &plan.renders[c.lod].settings;
    out.exact = &*made[c.exact].result;
    out.lod = &*made[c.lod].result;
    out.noise = &*made[c.noise].result;
    out.noise_seed = plan.renders[c.noise].settings.seed;
    if (!c.reference) return out;
    out.reference = &*made[*c.reference].reference;
    const Made* bias = c.bias ? &made[*c.bias] : nullptr;
    if (bias) out.bias_key = bias->bias_key;
    out.reference_inputs =
        reference_inputs(*out.reference, out.settings->mode, *out.exact,
                         c.exact_more ? made[*c.exact_more].repetitions : no_repetitions, *out.lod,
                         c.lod_more ? made[*c.lod_more].repetitions : no_repetitions,
                         bias ? &*bias->bias : nullptr, ro.bias_spp);
    return out;
}

}  // namespace

void run_comparisons(const ComparisonPlan& plan, const ReferenceOptions& reference,
                     Progress& progress, const ComparisonCallbacks& callbacks) {
    const RenderMaker maker(reference, progress, plan.total);
    const std::vector<size_t> last = plan.last_uses();
    std::vector<Made> made(plan.renders.size());
    for (size_t i = 0; i < plan.comparisons.size(); ++i) {
        const PlannedComparison& c = plan.comparisons[i];
        const RenderSession& session = callbacks.session_for(i);
        for (size_t r = c.first; r < c.end; ++r) made[r] = maker.make(plan.renders[r], session);
        callbacks.compared(i, renders_of(plan, c, made, reference));
        for (size_t r = 0; r < c.end; ++r)
            if (last[r] == i) made[r] = {};  // one batch's renders in memory at a time
    }
}

RenderComparison comparison_of(const RenderSession& session, const std::string& scene,
                               const ComparisonRenders& renders) {
    RenderComparison comparison;
    comparison.scene = scene;
    comparison.triangles = session.prepared.scene.triangle_count();
    comparison.bvh_format = bvh::format_name(session.format);
    comparison.backend = session.backend->name();
    comparison.settings = *renders.settings;
    comparison.noise_seed = renders.noise_seed;
    comparison.exact = renders.exact;
    comparison.lod = renders.lod;
    comparison.noise = renders.noise;
    comparison.view = view_json(session.prepared.view);
    if (!session.sensitivity.empty()) comparison.sensitivity = &session.sensitivity;
    if (session.context.area_sampler)
        comparison.area_sampler_bytes = session.context.area_sampler->memory_bytes();
    if (renders.reference) comparison.reference = &renders.reference_inputs;
    count_lights(session.prepared.scene, comparison);
    return comparison;
}

}  // namespace bvhsim::render
