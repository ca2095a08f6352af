// A ray cost's JSON (render/ray_stats.h): the correctly named keys beside the deprecated
// *_fetches ones, with the same counts.
#include <gtest/gtest.h>

#include "bvhsim/render/ray_stats.h"

namespace bvhsim::render {
namespace {

TEST(RayCostJson, InstructionsAndReadsBesideTheDeprecatedFetches) {
    RayCost cost;
    cost.rays = 4;
    cost.box_fetches = 30;
    cost.tri_fetches = 7;
    cost.range_fetches = 2;
    const auto json = cost.to_json();
    EXPECT_EQ(json["box_instructions"], 30);
    EXPECT_EQ(json["tri_instructions"], 7);
    EXPECT_EQ(json["range_reads"], 2);
    EXPECT_EQ(json["node_reads"], 39);
    EXPECT_EQ(json["fetches"], json["node_reads"]);
    EXPECT_EQ(json["box_fetches"], json["box_instructions"]);
    EXPECT_EQ(json["tri_fetches"], json["tri_instructions"]);
    EXPECT_EQ(json["range_fetches"], json["range_reads"]);
}

}  // namespace
}  // namespace bvhsim::render
