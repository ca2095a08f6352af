// The why line and its reasons come from the report's numbers, for the ray type the extension
// acts on; and the distributions' nearest-rank percentiles.
#include <gtest/gtest.h>

#include "bvhsim/visits/distribution.h"
#include "bvhsim/visits/why_line.h"

namespace bvhsim::visits {
namespace {

using Json = nlohmann::ordered_json;

// A report (its keys by their instruction names, which the why line reads) with camera rays (exact
// in both runs) and AO rays that the extension acts on.
Json report() {
    Json outcome = Json::object();
    outcome["hit_both"] = {
        {"rays", 10}, {"ray_fraction", 0.1}, {"instruction_share", 0.2}, {"saving_share", 0.6}};
    outcome["miss_both"] = {
        {"rays", 80}, {"ray_fraction", 0.8}, {"instruction_share", 0.7}, {"saving_share", 0.0}};
    outcome["miss_to_hit"] = {
        {"rays", 10}, {"ray_fraction", 0.1}, {"instruction_share", 0.1}, {"saving_share", 0.4}};
    outcome["hit_to_miss"] = {{"rays", 0}, {"ray_fraction", 0.0}, {"saving_share", 0.0}};
    outcome["unpaired"] = {{"rays", 0}, {"ray_fraction", 0.0}, {"saving_share", 0.0}};
    Json ao_depth =
        Json::array({{{"depth", 0}, {"box_instructions", 60}, {"origin_inside_instructions", 60}},
                     {{"depth", 1}, {"box_instructions", 40}, {"origin_inside_instructions", 0}}});
    Json lod;
    lod["totals"] = {{"box_instructions", 150},
                     {"tri_instructions", 50},
                     {"box_instructions_saved", 40},
                     {"tri_instructions_saved", 10}};
    lod["rays"]["by_ray_type"]["ao"] = {{"miss_fraction", 0.8}, {"miss_instruction_share", 0.75}};
    lod["rays"]["by_ray_type"]["camera"] = {{"miss_fraction", 0.0},
                                            {"miss_instruction_share", 0.0}};
    lod["by_ray_type"]["ao"] = {
        {"box_instructions", 100},      {"tri_instructions", 0},        {"proxies", 5},
        {"box_instructions_saved", 40}, {"tri_instructions_saved", 10}, {"by_depth", ao_depth},
        {"by_outcome", outcome}};
    lod["by_ray_type"]["camera"] = {{"box_instructions", 500},
                                    {"tri_instructions", 50},
                                    {"proxies", 0},
                                    {"by_depth", Json::array()},
                                    {"by_outcome", outcome}};
    lod["accepted"] = {{"count", 5},
                       {"depth", {{"p10", 1}, {"p50", 1}}},
                       {"diagonal", {{"p50", 1.5}}},
                       {"distance", {{"p50", 2.25}}}};
    return {{"compared", true}, {"lod", lod}};
}

TEST(WhyLine, ComputedFromTheNumbersOfTheRayTypeTheExtensionActsOn) {
    const Json why = why_json(report(), "scene ao T = 30");
    const std::string line = why["why"];
    EXPECT_EQ(why["facts"]["main_ray_type"], "ao") << "most proxies, not most fetches";
    EXPECT_DOUBLE_EQ(why["facts"]["saving_fraction"].get<double>(), 50.0 / 250.0);
    EXPECT_DOUBLE_EQ(why["facts"]["main_ray_type_saving_fraction"].get<double>(), 50.0 / 150.0);
    EXPECT_DOUBLE_EQ(why["facts"]["origin_inside_box_share"].get<double>(), 0.6);
    EXPECT_DOUBLE_EQ(why["facts"]["main_ray_type_miss_instruction_share"].get<double>(), 0.75);
    EXPECT_EQ(why["facts"]["main_ray_type_miss_instruction_share"],
              why["facts"]["main_ray_type_miss_fetch_share"]);
    EXPECT_DOUBLE_EQ(why["facts"]["miss_both_instruction_share"].get<double>(), 0.7);
    EXPECT_EQ(why["facts"]["miss_both_instruction_share"], why["facts"]["miss_both_fetch_share"]);
    EXPECT_DOUBLE_EQ(why["facts"]["shallow_box_share"].get<double>(), 0.6) << "depth 0 only";
    EXPECT_EQ(line.rfind("scene ao T = 30: ", 0), 0u);
    for (const char* part :
         {"saves 20.0 % of node fetches (33.3 % of ao fetches)",
          "80.0 % of ao rays end on nothing and carry 75.0 %",
          "60.0 % of ao box fetches are boxes holding the ray origin", "depth 0 carries 60.0 %",
          "median depth 1, diagonal 1.500 at "
          "distance 2.250",
          "40.0 % of the ao saving comes from the 10.0 %"})
        EXPECT_NE(line.find(part), std::string::npos) << part << " in: " << line;
    ASSERT_EQ(why["reasons"].size(), 3u);
    EXPECT_EQ(why["reasons"][0]["reason"], "misses");         // 0.7
    EXPECT_EQ(why["reasons"][1]["reason"], "origin_inside");  // 0.6, before shallow (stable)
    EXPECT_EQ(why["reasons"][2]["reason"], "shallow");
}

TEST(WhyLine, AnExactRunAloneHasNoSavingToExplain) {
    Json r = report();
    r["exact"] = r["lod"];
    r.erase("lod");
    r["compared"] = false;
    EXPECT_NE(why_json(r, "x")["why"].get<std::string>().find("exact run only"), std::string::npos);
}

TEST(Distribution, NearestRankPercentiles) {
    std::vector<double> values = {5, 1, 4, 2, 3, 6, 7, 8, 9, 10};
    const auto d = distribution_json(values);
    EXPECT_EQ(d["count"].get<int>(), 10);
    EXPECT_DOUBLE_EQ(d["mean"].get<double>(), 5.5);
    EXPECT_DOUBLE_EQ(d["p10"].get<double>(), 1.0);
    EXPECT_DOUBLE_EQ(d["p50"].get<double>(), 5.0);
    EXPECT_DOUBLE_EQ(d["p90"].get<double>(), 9.0);
    EXPECT_DOUBLE_EQ(d["p99"].get<double>(), 10.0);
    EXPECT_DOUBLE_EQ(d["max"].get<double>(), 10.0);
    std::vector<double> none;
    EXPECT_TRUE(distribution_json(none)["p50"].is_null());
}

}  // namespace
}  // namespace bvhsim::visits
