// The render field tables (render/render_fields.h): stats.json's cost and relative objects are
// the tables' fields in order, each read from the typed result, the schema's shapes are the
// same fields, and a field that was never declared cannot be read.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "bvhsim/render/render_fields.h"
#include "bvhsim/render/render_schema.h"
#include "bvhsim/timing/timing_schema.h"

namespace bvhsim::render {
namespace {

using Json = nlohmann::ordered_json;

RayCost sample_cost() {
    return {.rays = 4,
            .box_fetches = 30,
            .tri_fetches = 7,
            .range_fetches = 2,
            .proxies = 3,
            .misses = 1,
            .traversal_seconds = 0.5,
            .cycles = 900,
            .wave_cycles = 1200,
            .timed = true};
}

template <typename Source>
std::vector<std::string> names(const std::vector<ResultField<Source>>& table) {
    std::vector<std::string> out;
    for (const auto& entry : table) out.push_back(entry.field.name);
    return out;
}

std::vector<std::string> keys(const Json& object) {
    std::vector<std::string> out;
    for (const auto& item : object.items()) out.push_back(item.key());
    return out;
}

TEST(RenderFields, ACostsJsonIsTheTableInOrder) {
    const RayCost cost = sample_cost();
    const Json json = cost.to_json();
    EXPECT_EQ(keys(json), names(cost_fields()));
    EXPECT_EQ(json["node_reads"], 39);
    EXPECT_EQ(json["cycles"], 900);
    RayCost untimed = cost;
    untimed.timed = false;
    EXPECT_TRUE(untimed.to_json()["cycles"].is_null());
    EXPECT_TRUE(cost_field("wave_cycles").read(untimed).is_null());
    EXPECT_EQ(cost_field("box_instructions").read(cost), 30);
}

TEST(RenderFields, TheSchemaShapesAreTheTablesFields) {
    stats::Registry registry;
    timing::add_timing_shapes(registry);
    add_render_shapes(registry);
    std::vector<std::string> cost_shape, relative_shape;
    for (const stats::Field& f : registry.at("RayCost").fields) cost_shape.push_back(f.name);
    for (const stats::Field& f : registry.at("RelativeCost").fields)
        relative_shape.push_back(f.name);
    EXPECT_EQ(cost_shape, names(cost_fields()));
    EXPECT_EQ(relative_shape, names(relative_fields()));
    EXPECT_EQ(registry.at("RayCost").fields[1].deprecated, "box_instructions");
}

TEST(RenderFields, DeprecatedFieldsReadTheSameValueAsTheirReplacement) {
    const RayCost cost = sample_cost();
    RenderResult exact, lod;
    exact.cost.at(RayType::kCamera, 0) = cost;
    RayCost cheaper = cost;
    cheaper.box_fetches = 15;
    cheaper.cycles = 450;
    lod.cost.at(RayType::kCamera, 0) = cheaper;
    const RenderPair pair{exact, lod};
    int deprecated = 0;
    for (const CostField& entry : cost_fields())
        if (!entry.field.deprecated.empty()) {
            ++deprecated;
            EXPECT_EQ(entry.read(cost), cost_field(entry.field.deprecated).read(cost));
        }
    for (const RelativeField& entry : relative_fields())
        if (!entry.field.deprecated.empty()) {
            ++deprecated;
            EXPECT_EQ(entry.read(pair), relative_field(entry.field.deprecated).read(pair));
        }
    EXPECT_EQ(deprecated, 7);
    EXPECT_DOUBLE_EQ(relative_field("box_instructions").read(pair).get<double>(), 0.5);
    EXPECT_DOUBLE_EQ(relative_field("cycles").read(pair).get<double>(), 0.5);
    EXPECT_DOUBLE_EQ(relative_field("node_reads").read(pair).get<double>(), 24.0 / 39.0);
    lod.cost.at(RayType::kCamera, 0).timed = false;
    EXPECT_TRUE(relative_field("cycles").read(pair).is_null()) << "modeled only when both are";
}

TEST(RenderFields, AnUndeclaredFieldCannotBeRead) {
    EXPECT_THROW(cost_field("fetch_count"), std::logic_error);
    EXPECT_THROW(relative_field("rays"), std::logic_error);
}

}  // namespace
}  // namespace bvhsim::render
