// The plan of a sweep's cells (study/sweep_runner.h cell_requests, render/comparison_plan.h):
// what the cells of a grid share.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "bvhsim/study/sweep_runner.h"
#include "study_grids.h"

namespace bvhsim::study {
namespace {

using test::all_of;
using test::small_grid;

std::map<std::string, int> kind_counts(const render::ComparisonPlan& plan) {
    std::map<std::string, int> out;
    for (const auto& r : plan.renders) ++out[render::planned_kind_name(r.kind)];
    return out;
}

render::ComparisonPlan plan_of(const SweepGrid& grid, const std::vector<SweepCell>& cells) {
    return render::plan_comparisons(cell_requests(grid, all_of(cells)), grid.reference,
                                    render::PlanLayout::kGrid);
}

TEST(SweepPlan, TwoAnglesTimesTwoPoliciesShareOneExactRenderAndOneReference) {
    SweepGrid grid = small_grid();
    grid.reference.spp = 4;
    grid.reference.seeds = 2;
    grid.reference.bias_spp = 2;
    const auto cells = grid_cells(grid, true);
    ASSERT_EQ(cells.size(), 4u);
    const auto plan = plan_of(grid, cells);
    EXPECT_EQ(kind_counts(plan), (std::map<std::string, int>{{"reference", 1},
                                                             {"exact", 1},
                                                             {"noise_floor", 1},
                                                             {"exact_repetitions", 1},
                                                             {"lod_bias", 4},
                                                             {"lod", 4},
                                                             {"lod_repetitions", 4}}));
    std::set<size_t> exact, reference, lod, bias;
    for (const auto& c : plan.comparisons) {
        exact.insert(c.exact);
        reference.insert(*c.reference);
        lod.insert(c.lod);
        bias.insert(*c.bias);
    }
    EXPECT_EQ(exact.size(), 1u);
    EXPECT_EQ(reference.size(), 1u);
    EXPECT_EQ(lod.size(), 4u);
    EXPECT_EQ(bias.size(), 4u);
    // Per group its reference, per batch exact + noise + 1 repetition, per cell bias + LOD + 1
    // repetition: 1 + 3 + 4 x 3.
    EXPECT_EQ(plan.total, 16.0);
    // The labels the progress bar shows.
    EXPECT_EQ(plan.renders[0].label, "cornell reference");
    EXPECT_EQ(plan.renders[1].label, "cornell exact");
    EXPECT_EQ(plan.renders[2].label, "cornell noise");
    EXPECT_EQ(plan.renders[plan.comparisons[0].lod].label, cells[0].name);
}

TEST(SweepPlan, TwoSppsAreTwoBatchesOfOneGroup) {
    SweepGrid grid = small_grid();
    grid.spps = {1, 2};
    grid.spps_given = true;
    grid.policies = {traversal::AcceptPolicy{}};
    grid.reference.spp = 4;
    grid.reference.bias_spp = 2;
    const auto cells = grid_cells(grid, true);
    ASSERT_EQ(cells.size(), 4u);  // 2 spps x 2 angles
    const auto plan = plan_of(grid, cells);
    EXPECT_EQ(
        kind_counts(plan),
        (std::map<std::string, int>{
            {"reference", 1}, {"exact", 2}, {"noise_floor", 2}, {"lod_bias", 2}, {"lod", 4}}));
    EXPECT_EQ(plan.renders[plan.comparisons[2].exact].label, "cornell 2 spp exact");
    EXPECT_EQ(plan.comparisons[0].bias, plan.comparisons[2].bias);  // T = 10 at spp 1 and 2
}

TEST(SweepPlan, PathTracingCellsOfEveryConeShareTheExactRendersOfTheGridCone) {
    SweepGrid grid = small_grid();
    grid.modes = {render::RenderMode::kPt};
    grid.angles = {10.0f};
    grid.policies = {traversal::AcceptPolicy{}};
    grid.shadow_cones = {render::ShadowCone::kDeeper, render::ShadowCone::kExact};
    const auto cells = grid_cells(grid, true);
    ASSERT_EQ(cells.size(), 2u);
    const auto plan = plan_of(grid, cells);
    EXPECT_EQ(plan.comparisons[0].exact, plan.comparisons[1].exact);
    EXPECT_EQ(plan.renders[plan.comparisons[0].exact].settings.shadow_cone,
              render::ShadowCone::kExact);
    EXPECT_EQ(plan.renders[plan.comparisons[0].lod].settings.shadow_cone,
              render::ShadowCone::kDeeper);
}

TEST(SweepPlan, WithoutReferenceACellIsItsLodRender) {
    const SweepGrid grid = small_grid();
    const auto cells = grid_cells(grid, true);
    const auto plan = plan_of(grid, cells);
    EXPECT_EQ(kind_counts(plan),
              (std::map<std::string, int>{{"exact", 1}, {"noise_floor", 1}, {"lod", 4}}));
    EXPECT_EQ(plan.total, 6.0);
}

}  // namespace
}  // namespace bvhsim::study
