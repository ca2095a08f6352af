#include "bvhsim/render/comparison_plan.h"

#include <map>
#include <tuple>

#include "bvhsim/render/render_report.h"

namespace bvhsim::render {
namespace {

// What a LOD bias render depends on within a group: the angle, the policy and the shadow cone
// (not the spp: it renders at --bias-spp).
using BiasId = std::tuple<float, ShadowCone, std::string>;

BiasId bias_id(const RenderSettings& lod) {
    return {lod.policy.angle_degrees, lod.shadow_cone, lod.policy.accept.name()};
}

class Planner {
  public:
    Planner(const ReferenceOptions& reference, PlanLayout layout)
        : m_ro(reference), m_layout(layout) {}

    void add(const ComparisonRequest& request) {
        PlannedComparison c;
        c.first = m_plan.renders.size();
        const bool new_group = m_plan.comparisons.empty() || request.group != m_group;
        const bool new_batch = new_group || request.batch != m_batch;
        if (new_group) m_bias_of.clear();
        m_group = request.group;
        m_batch = request.batch;
        if (m_layout == PlanLayout::kAlone) {
            add_batch(request, new_batch, c, true);
            add_group(request, new_group, c);
            add_repetitions(request, new_batch, c);
            add_bias(request, c);
        } else {
            add_group(request, new_group, c);
            add_batch(request, new_batch, c, false);
            add_repetitions(request, new_batch, c);
            add_bias(request, c);
            c.lod = add(PlannedKind::kLod, request.lod, request.labels.lod);
            add_lod_repetitions(request, c);
        }
        c.end = m_plan.renders.size();
        m_plan.comparisons.push_back(c);
    }

    ComparisonPlan take() { return std::move(m_plan); }

  private:
    struct Shared {
        size_t exact = 0, noise = 0;
        std::optional<size_t> reference, exact_more;
    };

    size_t add(PlannedKind kind, const RenderSettings& settings, const std::string& label,
               int units = 1, bool cached = false) {
        PlannedRender r;
        r.kind = kind;
        r.settings = settings;
        r.label = label;
        r.comparison = m_plan.comparisons.size();
        r.done_before = m_plan.total;
        r.units = units;
        r.cached = cached;
        m_plan.total += units;
        m_plan.renders.push_back(std::move(r));
        return m_plan.renders.size() - 1;
    }

    static RenderSettings exact_of(const ComparisonRequest& request) {
        RenderSettings exact = exact_settings(request.lod);
        if (request.exact_shadow_cone) exact.shadow_cone = *request.exact_shadow_cone;
        return exact;
    }

    // The exact render and the noise floor (alone: the LOD render between them).
    void add_batch(const ComparisonRequest& request, bool new_batch, PlannedComparison& c,
                   bool lod_between) {
        if (new_batch) {
            const RenderSettings exact = exact_of(request);
            RenderSettings noise = exact;
            noise.seed = noise_floor_seed(request.lod.seed);
            m_shared.exact = add(PlannedKind::kExact, exact, request.labels.exact);
            if (lod_between) c.lod = add(PlannedKind::kLod, request.lod, request.labels.lod);
            m_shared.noise = add(PlannedKind::kNoiseFloor, noise, request.labels.noise);
        } else if (lod_between) {
            c.lod = add(PlannedKind::kLod, request.lod, request.labels.lod);
        }
        c.exact = m_shared.exact;
        c.noise = m_shared.noise;
    }

    // The reference converges the exact render; its key leaves out the shadow cone, so any
    // request of the group gives the same one.
    void add_group(const ComparisonRequest& request, bool new_group, PlannedComparison& c) {
        if (new_group) {
            m_shared.reference.reset();
            if (m_ro.enabled())
                m_shared.reference = add(PlannedKind::kReference, exact_settings(request.lod),
                                         request.labels.reference, 1, true);
        }
        c.reference = m_shared.reference;
    }

    // The exact repetitions (a new batch's), and alone also the LOD's.
    void add_repetitions(const ComparisonRequest& request, bool new_batch, PlannedComparison& c) {
        const bool repeated = m_ro.enabled() && m_ro.seeds > 1;
        if (new_batch) {
            m_shared.exact_more.reset();
            if (repeated)
                m_shared.exact_more = add(PlannedKind::kExactRepetitions, exact_of(request),
                                          request.labels.exact, m_ro.seeds - 1);
        }
        c.exact_more = m_shared.exact_more;
        if (m_layout == PlanLayout::kAlone) add_lod_repetitions(request, c);
    }

    void add_lod_repetitions(const ComparisonRequest& request, PlannedComparison& c) {
        if (m_ro.enabled() && m_ro.seeds > 1)
            c.lod_more =
                add(PlannedKind::kLodRepetitions, request.lod, request.labels.lod, m_ro.seeds - 1);
    }

    // One bias render per (angle, policy, cone) of a group: it does not depend on the spp.
    void add_bias(const ComparisonRequest& request, PlannedComparison& c) {
        if (!m_ro.enabled() || m_ro.bias_spp <= 0) return;
        const BiasId id = bias_id(request.lod);
        auto it = m_bias_of.find(id);
        if (it == m_bias_of.end()) {
            RenderSettings bias = request.lod;
            bias.spp = m_ro.bias_spp;
            const size_t r = add(PlannedKind::kLodBias, bias, request.labels.bias, 1,
                                 m_layout == PlanLayout::kGrid);
            it = m_bias_of.emplace(id, r).first;
        }
        c.bias = it->second;
    }

    const ReferenceOptions& m_ro;
    const PlanLayout m_layout;
    ComparisonPlan m_plan;
    std::string m_group, m_batch;
    Shared m_shared;
    std::map<BiasId, size_t> m_bias_of;
};

}  // namespace

const char* planned_kind_name(PlannedKind kind) {
    // In the enum's order.
    constexpr const char* kNames[] = {
        "exact",           "lod",     "noise_floor", "reference", "exact_repetitions",
        "lod_repetitions", "lod_bias"};
    return kNames[static_cast<int>(kind)];
}

std::vector<size_t> ComparisonPlan::last_uses() const {
    std::vector<size_t> last(renders.size(), 0);
    for (size_t i = 0; i < comparisons.size(); ++i) {
        const PlannedComparison& c = comparisons[i];
        for (const size_t r : {c.exact, c.lod, c.noise}) last[r] = i;
        for (const auto& r : {c.reference, c.exact_more, c.lod_more, c.bias})
            if (r) last[*r] = i;
    }
    return last;
}

ComparisonPlan plan_comparisons(const std::vector<ComparisonRequest>& requests,
                                const ReferenceOptions& reference, PlanLayout layout) {
    Planner planner(reference, layout);
    for (const ComparisonRequest& request : requests) planner.add(request);
    return planner.take();
}

}  // namespace bvhsim::render
