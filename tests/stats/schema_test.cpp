// The schema registry (bvhsim/stats/schema.h): shapes register once, and a value conforms
// exactly when it has every required field, no other field, and the registered types.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bvhsim/stats/schema.h"

namespace bvhsim::stats {
namespace {

Registry example() {
    Registry registry;
    registry.add({"Cost",
                  "a cost",
                  {{"rays", integer(), "rays", "rays traced"},
                   {"cycles", integer(true), "cycles", "null without timing"},
                   {"label", text(), "", "optional", false}}});
    registry.add({"Render",
                  "a render",
                  {{"total", shape("Cost"), "", ""},
                   {"by_type", map_of("Cost"), "", "per ray type"},
                   {"warnings", array_of("string"), "", ""},
                   {"value", scalar(), "", ""}}});
    return registry;
}

nlohmann::json good() {
    return nlohmann::json::parse(R"({"total": {"rays": 4, "cycles": null},
        "by_type": {"ao": {"rays": 1, "cycles": 9, "label": "x"}}, "warnings": ["w"],
        "value": true})");
}

TEST(SchemaRegistry, AConformingValueHasNoViolations) {
    EXPECT_TRUE(example().violations(good(), "Render").empty());
}

TEST(SchemaRegistry, EachKindOfViolationIsNamedByItsPath) {
    const Registry registry = example();
    auto first = [&](nlohmann::json value) {
        const auto v = registry.violations(value, "Render");
        return v.empty() ? std::string("none") : v.front();
    };
    nlohmann::json value = good();
    value["extra"] = 1;
    EXPECT_EQ(first(value), "extra: not a field of Render");
    value = good();
    value.erase("warnings");
    EXPECT_EQ(first(value), "warnings: missing from Render");
    value = good();
    value["total"]["rays"] = "four";
    EXPECT_EQ(first(value), "total.rays: expected integer, got string");
    value = good();
    value["total"]["rays"] = nullptr;
    EXPECT_EQ(first(value), "total.rays: null where a value is required");
    value = good();
    value["by_type"]["bounce"] = {{"rays", 1.5}, {"cycles", 2}};
    EXPECT_EQ(first(value), "by_type.bounce.rays: expected integer, got number");
    value = good();
    value["warnings"].push_back(3);
    EXPECT_EQ(first(value), "warnings[1]: expected string, got integer");
    value = good();
    value["value"] = nlohmann::json::array();
    EXPECT_EQ(first(value), "value: expected scalar, got array");
}

TEST(SchemaRegistry, AShapeRegistersOnce) {
    Registry registry = example();
    EXPECT_THROW(registry.add({"Cost", "again", {}}), std::logic_error);
    EXPECT_THROW(registry.at("Missing"), std::logic_error);
}

TEST(SchemaRegistry, JsonSchemaCarriesUnitsDocsAndRequiredFields) {
    const auto schema = example().json_schema({{"render.json", "Render"}});
    EXPECT_EQ(schema["documents"]["render.json"]["$ref"], "#/$defs/Render");
    const auto& cost = schema["$defs"]["Cost"];
    EXPECT_EQ(cost["additionalProperties"], false);
    EXPECT_EQ(cost["required"], nlohmann::ordered_json::array({"rays", "cycles"}));
    EXPECT_EQ(cost["properties"]["rays"]["unit"], "rays");
    EXPECT_EQ(cost["properties"]["rays"]["description"], "rays traced");
    EXPECT_EQ(cost["properties"]["cycles"]["anyOf"][1]["type"], "null");
    EXPECT_EQ(schema["$defs"]["Render"]["properties"]["by_type"]["additionalProperties"]["$ref"],
              "#/$defs/Cost");
}

TEST(SchemaRegistry, ADeprecatedFieldSaysWhatToReadInstead) {
    std::vector<Field> fields = {{"fetches", integer(), "instructions", "node instructions"},
                                 {"node_reads", integer(), "reads", "node reads"}};
    deprecate(fields, "fetches", "node_reads");
    EXPECT_THROW(deprecate(fields, "fetches", "missing"), std::logic_error);
    EXPECT_THROW(deprecate(fields, "missing", "node_reads"), std::logic_error);
    Registry registry;
    registry.add({"Cost", "a cost", fields});
    const auto schema = registry.json_schema({});
    const auto& properties = schema["$defs"]["Cost"]["properties"];
    EXPECT_EQ(properties["fetches"]["deprecated"], true);
    EXPECT_EQ(properties["fetches"]["description"],
              "node instructions (deprecated: read node_reads)");
    EXPECT_FALSE(properties["node_reads"].contains("deprecated"));
    // Still a field: files that write it conform.
    EXPECT_TRUE(registry.violations({{"fetches", 1}, {"node_reads", 1}}, "Cost").empty());
}

}  // namespace
}  // namespace bvhsim::stats
