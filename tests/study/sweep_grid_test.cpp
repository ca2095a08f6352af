// The sweep grid (study/sweep_grid.h): cells in table order, run names, content keys that
// depend on a cell's own content only, and the batch and group ids that decide what cells share.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "study_grids.h"

namespace bvhsim::study {
namespace {

using test::small_grid;

TEST(SweepGrid, CellsComeInTableOrderWithTheirNames) {
    const auto cells = grid_cells(small_grid(), true);
    ASSERT_EQ(cells.size(), 4u);
    for (size_t i = 0; i < cells.size(); ++i) EXPECT_EQ(cells[i].index, i);
    EXPECT_EQ(cells[0].name, "cornell_ao_L0.34641_T10");
    EXPECT_EQ(cells[1].name, "cornell_ao_L0.34641_T10_Pdither-spread-0.5");
    EXPECT_EQ(cells[2].name, "cornell_ao_L0.34641_T30");
    EXPECT_EQ(cells[0].settings.policy.angle_degrees, 10.0f);
    EXPECT_EQ(cells[3].settings.policy.angle_degrees, 30.0f);
}

TEST(SweepGrid, AnglesAndPoliciesShareABatchSppsShareAGroup) {
    SweepGrid grid = small_grid();
    grid.spps = {1, 2};
    const auto cells = grid_cells(grid, true);
    ASSERT_EQ(cells.size(), 8u);
    std::set<std::string> keys, batches, groups;
    for (const auto& cell : cells) {
        keys.insert(cell.key);
        batches.insert(cell.batch);
        groups.insert(cell.group);
        EXPECT_EQ(cell.key.size(), 32u);
    }
    EXPECT_EQ(keys.size(), 8u);
    EXPECT_EQ(batches.size(), 2u);
    EXPECT_EQ(groups.size(), 1u);
}

TEST(SweepGrid, AKeyDependsOnTheCellAloneNotOnTheRestOfTheGrid) {
    SweepGrid one = small_grid();
    one.angles = {30.0f};
    const auto all = grid_cells(small_grid(), true);
    const auto alone = grid_cells(one, true);
    EXPECT_EQ(alone[0].key, all[2].key);  // T = 30, paper
    EXPECT_EQ(alone[0].batch, all[2].batch);
    SweepGrid other_seed = one;
    other_seed.base.seed = 2;
    EXPECT_NE(grid_cells(other_seed, true)[0].key, alone[0].key);
}

TEST(SweepGrid, SharedIdsOnlyWithAReference) {
    SweepGrid grid = small_grid();
    EXPECT_TRUE(grid_cells(grid, true)[0].reference_id.empty());
    grid.reference.spp = 4;
    grid.reference.bias_spp = 2;
    const auto cells = grid_cells(grid, true);
    EXPECT_FALSE(cells[0].reference_id.empty());
    EXPECT_EQ(cells[0].reference_id, cells[3].reference_id);
    EXPECT_NE(cells[0].bias_id, cells[2].bias_id);  // another angle
    const auto line = cell_json(cells[0]);
    EXPECT_EQ(line["shared"].size(), 2u);
    EXPECT_EQ(line["run_dir"], "runs/" + cells[0].name);
}

TEST(SweepGrid, AMissingSceneThrowsWhenStrictElseMarksItsCells) {
    SweepGrid grid = small_grid();
    grid.scenes = {"no_such_scene", "cornell"};
    EXPECT_THROW(grid_cells(grid, true), std::exception);
    const auto cells = grid_cells(grid, false);
    ASSERT_EQ(cells.size(), 8u);
    EXPECT_FALSE(cells[0].error.empty());
    EXPECT_TRUE(cells[4].error.empty());
    EXPECT_EQ(cell_json(cells[0])["error"], cells[0].error);
}

}  // namespace
}  // namespace bvhsim::study
