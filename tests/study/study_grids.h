// A small sweep grid for the study tests: the Cornell box, ambient occlusion, one AO length,
// two angles and two policies, no timing.
#pragma once

#include "bvhsim/study/sweep_grid.h"
#include "bvhsim/traversal/lod_accept_policy.h"

namespace bvhsim::study::test {

inline SweepGrid small_grid() {
    SweepGrid grid;
    grid.base.width = 8;
    grid.base.height = 4;
    grid.base.spp = 1;
    grid.scenes = {"cornell"};
    grid.views = {scene::ViewRequest{}};
    grid.modes = {render::RenderMode::kAo};
    grid.ao_lengths = {"auto"};
    grid.spps = {1};
    grid.angles = {10.0f, 30.0f};
    grid.policies = {traversal::AcceptPolicy{}, traversal::parse_accept_policy("dither")};
    grid.shadow_cones = {render::ShadowCone::kExact};
    grid.backend = "cpu";
    grid.threads = 1;
    return grid;
}

inline std::vector<const SweepCell*> all_of(const std::vector<SweepCell>& cells) {
    std::vector<const SweepCell*> out;
    for (const auto& cell : cells) out.push_back(&cell);
    return out;
}

}  // namespace bvhsim::study::test
