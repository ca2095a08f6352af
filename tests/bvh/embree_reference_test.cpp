// Our SAH cost against Embree's rtcBuildBVH on the same triangles (same formula, same
// constants): a binned builder should be within a sane factor of Embree's.
#include <gtest/gtest.h>

#include "bvhsim/bvh/build_bvh.h"
#include "bvhsim/bvh/bvh_statistics.h"
#include "bvhsim/bvh/embree_reference.h"
#include "bvhsim/scene/scene_source.h"

namespace bvhsim::bvh {
namespace {

TEST(EmbreeReference, OurSahCostIsWithinOneAndAHalfOfEmbrees) {
    for (const char* name : {"cornell", "torus", "leaves", "deep", "loft"}) {
        SCOPED_TRACE(name);
        const scene::Scene scene = scene::load_scene(name);
        const BvhStatistics ours = measure_bvh(build_bvh(scene).image.words);
        const EmbreeReport embree = run_embree_reference(scene);
        EXPECT_GT(embree.builder_sah_cost, 0.0);
        EXPECT_EQ(embree.builder_leaves, scene.triangle_count());
        EXPECT_LE(ours.sah_cost, 1.5 * embree.builder_sah_cost);
        EXPECT_GT(embree.scene_build_seconds, 0.0);
    }
}

}  // namespace
}  // namespace bvhsim::bvh
