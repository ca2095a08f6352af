// Whole-model properties over the instruction corpus (docs/instruction.md §14).
#include <gtest/gtest.h>

#include "isa_test_util.h"
#include "vector_corpus.h"

namespace bvhsim::isa::test {
namespace {

TEST(Corpus, LodOffEqualsBaselineAndLodNeverChangesResultWords) {
    for (const IsaCase& c : instruction_corpus()) {
        const BvhDescriptor desc = decode_descriptor(c.tsharp);
        const RayOperands op = decode_vgprs(c.vgprs, false);
        const auto base = image_bvh_intersect_ray(c.memory, desc, op, c.options);
        const auto off =
            image_bvh_intersect_ray_lod(c.memory, desc, op, {0.0f, 0.0f, 0u, 0.0f, 0u}, c.options);
        const auto on = image_bvh_intersect_ray_lod(c.memory, desc, op, c.lod, c.options);
        ASSERT_EQ(off.result, base.result);
        ASSERT_EQ(on.result, base.result);
        for (int i = 0; i < 4; ++i) {
            ASSERT_EQ(bvh_approx_accepted(off.approx[i]), 0u);
            // Approx words only beside valid box results; a proxy distance is a decoded t0
            // that is never NaN.
            if (base.result[i] == BVH_INVALID_NODE ||
                !bvh_is_box_type(bvh_node_type(op.node_pointer))) {
                ASSERT_EQ(on.approx[i], 0u);
            } else {
                ASSERT_FALSE(std::isnan(bvh_approx_distance(on.approx[i])));
                ASSERT_GE(bvh_approx_distance(on.approx[i]), 0.0f);
            }
        }
    }
}

TEST(Corpus, NaNLodOperandsNeverAccept) {
    for (const IsaCase& c : instruction_corpus(5000)) {
        const auto r = image_bvh_intersect_ray_lod(c.memory, decode_descriptor(c.tsharp),
                                                   decode_vgprs(c.vgprs, false),
                                                   {kNaN, c.lod.width, 0u, 0.0f, 0u}, c.options);
        for (uint32_t word : r.approx) ASSERT_EQ(bvh_approx_accepted(word), 0u);
    }
}

}  // namespace
}  // namespace bvhsim::isa::test
