// The comparison plan (render/comparison_plan.h): which renders one comparison needs, in which
// order, what consecutive comparisons share, the progress count; and its execution
// (render/comparison_run.h) on a small built-in scene: the progress it reports and the renders
// each comparison is handed.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bvhsim/render/comparison_plan.h"
#include "bvhsim/render/comparison_run.h"
#include "bvhsim/render/render_report.h"

namespace bvhsim::render {
namespace {

std::vector<std::string> kinds(const ComparisonPlan& plan) {
    std::vector<std::string> out;
    for (const auto& r : plan.renders) out.push_back(planned_kind_name(r.kind));
    return out;
}

ComparisonRequest request(float angle, const std::string& batch, const std::string& group,
                          int spp = 1) {
    ComparisonRequest r;
    r.lod.width = 8;
    r.lod.height = 4;
    r.lod.spp = spp;
    r.lod.policy.angle_degrees = angle;
    r.batch = batch;
    r.group = group;
    return r;
}

ReferenceOptions with_reference(int seeds, int bias_spp) {
    ReferenceOptions ro;
    ro.spp = 4;
    ro.seeds = seeds;
    ro.bias_spp = bias_spp;
    return ro;
}

TEST(ComparisonPlan, AloneWithoutReferenceIsExactLodNoise) {
    const auto plan = plan_comparisons({request(30, "", "")}, {}, PlanLayout::kAlone);
    EXPECT_EQ(kinds(plan), (std::vector<std::string>{"exact", "lod", "noise_floor"}));
    EXPECT_EQ(plan.total, 3.0);
    for (size_t i = 0; i < 3; ++i) EXPECT_EQ(plan.renders[i].done_before, double(i));
    EXPECT_EQ(plan.renders[0].settings.policy.angle_degrees, 0.0f);  // exact: T = 0
    EXPECT_EQ(plan.renders[1].settings.policy.angle_degrees, 30.0f);
    EXPECT_EQ(plan.renders[2].settings.seed, noise_floor_seed(1));
    EXPECT_EQ(plan.renders[2].settings.policy.angle_degrees, 0.0f);
    ASSERT_EQ(plan.comparisons.size(), 1u);
    const auto& c = plan.comparisons[0];
    EXPECT_EQ(c.exact, 0u);
    EXPECT_EQ(c.lod, 1u);
    EXPECT_EQ(c.noise, 2u);
    EXPECT_FALSE(c.reference || c.exact_more || c.lod_more || c.bias);
    EXPECT_EQ(c.end, 3u);
}

TEST(ComparisonPlan, AloneWithReferenceRendersTheConvergedOnesAfter) {
    const auto plan =
        plan_comparisons({request(30, "", "")}, with_reference(3, 8), PlanLayout::kAlone);
    EXPECT_EQ(kinds(plan),
              (std::vector<std::string>{"exact", "lod", "noise_floor", "reference",
                                        "exact_repetitions", "lod_repetitions", "lod_bias"}));
    // 4 + 2 (K - 1) + 1 units: the count `bvhsim render` reported before the plan.
    EXPECT_EQ(plan.total, 9.0);
    EXPECT_EQ(plan.renders[4].units, 2);
    EXPECT_EQ(plan.renders[5].done_before, 6.0);
    EXPECT_EQ(plan.renders[6].done_before, 8.0);
    EXPECT_TRUE(plan.renders[3].cached);
    EXPECT_FALSE(plan.renders[6].cached);  // a lone bias render is not cached
    EXPECT_EQ(plan.renders[6].settings.spp, 8);
    EXPECT_EQ(plan.renders[6].settings.policy.angle_degrees, 30.0f);
    EXPECT_EQ(plan.renders[3].settings.policy.angle_degrees, 0.0f);
    EXPECT_EQ(plan.renders[4].settings.policy.angle_degrees, 0.0f);
    const auto& c = plan.comparisons[0];
    EXPECT_EQ(c.reference, 3u);
    EXPECT_EQ(c.exact_more, 4u);
    EXPECT_EQ(c.lod_more, 5u);
    EXPECT_EQ(c.bias, 6u);
}

TEST(ComparisonPlan, OneSeedHasNoRepetitions) {
    const auto plan =
        plan_comparisons({request(30, "", "")}, with_reference(1, 0), PlanLayout::kAlone);
    EXPECT_EQ(kinds(plan), (std::vector<std::string>{"exact", "lod", "noise_floor", "reference"}));
    EXPECT_EQ(plan.total, 4.0);
}

TEST(ComparisonPlan, GridSharesTheBatchAndTheGroup) {
    const auto plan = plan_comparisons({request(10, "b", "g"), request(30, "b", "g")},
                                       with_reference(2, 4), PlanLayout::kGrid);
    EXPECT_EQ(kinds(plan), (std::vector<std::string>{
                               "reference", "exact", "noise_floor", "exact_repetitions", "lod_bias",
                               "lod", "lod_repetitions", "lod_bias", "lod", "lod_repetitions"}));
    const auto& a = plan.comparisons[0];
    const auto& b = plan.comparisons[1];
    EXPECT_EQ(a.exact, b.exact);
    EXPECT_EQ(a.noise, b.noise);
    EXPECT_EQ(a.reference, b.reference);
    EXPECT_EQ(a.exact_more, b.exact_more);
    EXPECT_NE(a.lod, b.lod);
    EXPECT_NE(a.bias, b.bias);  // another angle: another bias render
    EXPECT_TRUE(plan.renders[*a.bias].cached);
    EXPECT_EQ(b.first, 7u);
    EXPECT_EQ(plan.renders[7].comparison, 1u);
    EXPECT_EQ(plan.total, 10.0);
    // The shared renders go with the last comparison that uses them.
    const auto last = plan.last_uses();
    EXPECT_EQ(last[a.exact], 1u);
    EXPECT_EQ(last[*a.reference], 1u);
    EXPECT_EQ(last[a.lod], 0u);
}

TEST(ComparisonPlan, GridBiasRenderIsPerAngleWithinAGroup) {
    // Two spps of one angle: two batches, one reference and one bias render; a new group
    // renders both again.
    const auto plan = plan_comparisons(
        {request(10, "b1", "g", 1), request(10, "b2", "g", 2), request(10, "b3", "h", 1)},
        with_reference(1, 4), PlanLayout::kGrid);
    const auto& c = plan.comparisons;
    EXPECT_NE(c[0].exact, c[1].exact);
    EXPECT_EQ(c[0].reference, c[1].reference);
    EXPECT_EQ(c[0].bias, c[1].bias);
    EXPECT_NE(c[1].reference, c[2].reference);
    EXPECT_NE(c[1].bias, c[2].bias);
    EXPECT_EQ(plan.renders[c[1].exact].settings.spp, 2);
    EXPECT_EQ(plan.renders[*c[0].bias].settings.spp, 4);
}

TEST(ComparisonPlan, GridExactRendersTakeTheGridShadowCone) {
    ComparisonRequest deeper = request(10, "b", "g");
    deeper.lod.mode = RenderMode::kPt;
    deeper.lod.shadow_cone = ShadowCone::kDeeper;
    deeper.exact_shadow_cone = ShadowCone::kExact;
    const auto plan = plan_comparisons({deeper}, {}, PlanLayout::kGrid);
    const auto& c = plan.comparisons[0];
    EXPECT_EQ(plan.renders[c.exact].settings.shadow_cone, ShadowCone::kExact);
    EXPECT_EQ(plan.renders[c.noise].settings.shadow_cone, ShadowCone::kExact);
    EXPECT_EQ(plan.renders[c.lod].settings.shadow_cone, ShadowCone::kDeeper);
}

// Records what a run reports.
class RecordingProgress final : public Progress {
  public:
    void set_label(std::string label) override { labels.push_back(std::move(label)); }
    void update(double done, double total) override {
        last_done = done;
        last_total = total;
    }
    std::vector<std::string> labels;
    double last_done = -1, last_total = -1;
};

std::unique_ptr<RenderSession> cornell() {
    return open_render_session(traversal::make_backend("cpu", 1), "cornell", 1, false);
}

TEST(ComparisonRun, AloneReportsEveryRenderAndHandsTheComparisonItsRenders) {
    const auto session = cornell();
    ReferenceOptions ro = with_reference(2, 2);
    ro.cache_dir =
        (std::filesystem::path(BVHSIM_BINARY_DIR) / "test_tmp" / "comparison_run").string();
    std::filesystem::remove_all(ro.cache_dir);
    const auto plan = plan_comparisons({request(30, "", "")}, ro, PlanLayout::kAlone);
    RecordingProgress progress;
    int compared = 0;
    ComparisonCallbacks callbacks;
    callbacks.session_for = [&](size_t) -> const RenderSession& { return *session; };
    callbacks.compared = [&](size_t i, const ComparisonRenders& renders) {
        ++compared;
        EXPECT_EQ(i, 0u);
        EXPECT_EQ(renders.noise_seed, noise_floor_seed(1));
        ASSERT_NE(renders.reference, nullptr);
        EXPECT_EQ(renders.reference_inputs.exact.size(), 2u);
        EXPECT_EQ(renders.reference_inputs.lod.size(), 2u);
        EXPECT_NE(renders.reference_inputs.bias, nullptr);
        EXPECT_TRUE(renders.bias_key.empty());  // not cached
        const RenderComparison c = comparison_of(*session, "cornell", renders);
        EXPECT_EQ(c.triangles, session->prepared.scene.triangle_count());
        EXPECT_EQ(c.settings.policy.angle_degrees, 30.0f);
        EXPECT_EQ(c.bvh_format, "radv");
        EXPECT_EQ(c.reference, &renders.reference_inputs);
    };
    run_comparisons(plan, ro, progress, callbacks);
    EXPECT_EQ(compared, 1);
    EXPECT_EQ(progress.labels,
              (std::vector<std::string>{"exact", "lod", "noise floor", "reference", "exact seed 2",
                                        "lod seed 2", "lod bias"}));
    EXPECT_EQ(progress.last_done, plan.total);
    EXPECT_EQ(progress.last_total, plan.total);
}

TEST(ComparisonRun, SharedRendersAreMadeOnce) {
    const auto session = cornell();
    const auto plan =
        plan_comparisons({request(10, "b", "g"), request(30, "b", "g")}, {}, PlanLayout::kGrid);
    RecordingProgress progress;
    std::vector<const RenderResult*> exacts;
    std::vector<size_t> sessions;
    ComparisonCallbacks callbacks;
    callbacks.session_for = [&](size_t i) -> const RenderSession& {
        sessions.push_back(i);
        return *session;
    };
    callbacks.compared = [&](size_t, const ComparisonRenders& renders) {
        exacts.push_back(renders.exact);
        EXPECT_EQ(renders.reference, nullptr);
    };
    run_comparisons(plan, {}, progress, callbacks);
    EXPECT_EQ(sessions, (std::vector<size_t>{0, 1}));
    ASSERT_EQ(exacts.size(), 2u);
    EXPECT_EQ(exacts[0], exacts[1]);
    EXPECT_EQ(progress.labels.size(), 4u);  // exact, noise floor, two LOD renders
}

}  // namespace
}  // namespace bvhsim::render
