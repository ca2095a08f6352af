// KHR_lights_punctual and KHR_materials_emissive_strength in the glTF loader: lights load
// with the extension's values and defaults, placed by their nodes' world transforms; emissive
// strength scales the emission; malformed light data is rejected with one line.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/constants.hpp>

#include "bvhsim/scene/fingerprint.h"
#include "bvhsim/scene/gltf_loader.h"
#include "gltf_test_files.h"

namespace bvhsim::scene {
namespace {

GltfLoadOptions quiet() {
    GltfLoadOptions options;
    options.warn = [](const std::string&) {};
    return options;
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

// A one-triangle file with the KHR_lights_punctual `lights` array and extra light nodes.
std::string with_lights(const std::string& lights, const std::string& light_nodes,
                        const std::string& scene_nodes) {
    const std::string file = test::one_triangle_gltf(R"("mesh": 0)", light_nodes, scene_nodes);
    return replace(file, R"({"asset": {"version": "2.0"},)",
                   R"({"asset": {"version": "2.0"}, "extensionsUsed": ["KHR_lights_punctual"],
 "extensions": {"KHR_lights_punctual": {"lights": )" +
                       lights + "}},");
}

Scene load_text(const std::string& test, const std::string& contents) {
    const auto file = test::scratch_dir(test) / "lights.gltf";
    test::write_file(file, contents);
    return load_gltf(file, quiet());
}

const std::string kThreeLights = R"([
  {"type": "point", "color": [1.0, 0.5, 0.25], "intensity": 10, "range": 5},
  {"type": "spot", "intensity": 40, "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}},
  {"type": "directional"}])";

// Node 1: the point light at (1, 2, 3) under a parent scaled by 2 (so at (2, 4, 6));
// node 3: the spot rotated -90 degrees about X (its -Z turns to -Y); node 4: the sun.
const std::string kLightNodes = R"(,
  {"children": [2], "scale": [2, 2, 2]},
  {"translation": [1, 2, 3], "extensions": {"KHR_lights_punctual": {"light": 0}}},
  {"translation": [0, 5, 0], "rotation": [-0.70710678, 0, 0, 0.70710678],
   "extensions": {"KHR_lights_punctual": {"light": 1}}},
  {"extensions": {"KHR_lights_punctual": {"light": 2}}})";

void expect_near(glm::vec3 a, glm::vec3 b) {
    EXPECT_NEAR(a.x, b.x, 1e-5f);
    EXPECT_NEAR(a.y, b.y, 1e-5f);
    EXPECT_NEAR(a.z, b.z, 1e-5f);
}

TEST(GltfLights, LoadWithTheirValuesPlacedByTheirNodes) {
    const Scene s = load_text("Lights", with_lights(kThreeLights, kLightNodes, "[0, 1, 3, 4]"));
    ASSERT_EQ(s.lights.size(), 3u);
    const PunctualLight& point = s.lights[0];
    EXPECT_EQ(point.type, LightType::kPoint);
    expect_near(point.color, {1.0f, 0.5f, 0.25f});
    EXPECT_FLOAT_EQ(point.intensity, 10.0f);  // the node's scale moves it, never scales it
    EXPECT_FLOAT_EQ(point.range, 5.0f);
    expect_near(point.position, {2.0f, 4.0f, 6.0f});
    const PunctualLight& spot = s.lights[1];
    EXPECT_EQ(spot.type, LightType::kSpot);
    expect_near(spot.color, glm::vec3(1.0f));  // default white
    EXPECT_FLOAT_EQ(spot.inner_cone_radians, 0.2f);
    EXPECT_FLOAT_EQ(spot.outer_cone_radians, 0.6f);
    EXPECT_FLOAT_EQ(spot.range, 0.0f);  // undefined: infinite
    expect_near(spot.position, {0.0f, 5.0f, 0.0f});
    expect_near(spot.direction, {0.0f, -1.0f, 0.0f});
    const PunctualLight& sun = s.lights[2];
    EXPECT_EQ(sun.type, LightType::kDirectional);
    EXPECT_FLOAT_EQ(sun.intensity, 1.0f);  // default
    expect_near(sun.direction, {0.0f, 0.0f, -1.0f});
    EXPECT_TRUE(has_light(s));
}

TEST(GltfLights, SpotDefaultsAndOneLightOnTwoNodes) {
    const std::string nodes = R"(,
  {"translation": [1, 0, 0], "extensions": {"KHR_lights_punctual": {"light": 0}}},
  {"translation": [2, 0, 0], "extensions": {"KHR_lights_punctual": {"light": 0}}})";
    const Scene s =
        load_text("TwoNodes", with_lights(R"([{"type": "spot", "spot": {}}])", nodes, "[0, 1, 2]"));
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_FLOAT_EQ(s.lights[0].inner_cone_radians, 0.0f);
    EXPECT_NEAR(s.lights[0].outer_cone_radians, glm::quarter_pi<float>(), 1e-6f);
    expect_near(s.lights[1].position, {2.0f, 0.0f, 0.0f});
}

TEST(GltfLights, ALightNotPlacedByANodeOfTheSceneIsNotThere) {
    const Scene s = load_text("Unplaced", with_lights(kThreeLights, "", "[0]"));
    EXPECT_TRUE(s.lights.empty());
    EXPECT_FALSE(has_light(s));
}

TEST(GltfLights, LightsChangeTheFingerprint) {
    const Scene lit = load_text("LitPrint", with_lights(kThreeLights, kLightNodes, "[0, 1]"));
    const Scene dark = load_text("DarkPrint", with_lights(kThreeLights, kLightNodes, "[0]"));
    EXPECT_NE(scene_fingerprint(lit), scene_fingerprint(dark));
}

TEST(GltfEmissiveStrength, MultipliesTheEmissiveFactor) {
    std::string file = test::one_triangle_gltf(R"("mesh": 0)");
    file = replace(file, R"("indices": 1})", R"("indices": 1, "material": 0})");
    file = replace(file, R"({"asset": {"version": "2.0"},)",
                   R"({"asset": {"version": "2.0"},
 "materials": [{"emissiveFactor": [1.0, 0.5, 0.25],
   "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}}},
  {"emissiveFactor": [1.0, 1.0, 1.0],
   "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 0}}}],)");
    const Scene s = load_text("Strength", file);
    expect_near(s.materials[0].emissive_factor, {4.0f, 2.0f, 1.0f});
    EXPECT_FALSE(s.materials[1].is_emissive());  // strength 0 turns the emitter off
    EXPECT_TRUE(has_light(s));
}

// Each malformed light is one line naming the file and the problem, never a crash.
void expect_rejected(const std::string& test, const std::string& contents,
                     const std::string& reason) {
    const auto file = test::scratch_dir(test) / "bad.gltf";
    test::write_file(file, contents);
    try {
        load_gltf(file, quiet());
        ADD_FAILURE() << test << ": loaded";
    } catch (const std::runtime_error& error) {
        const std::string message = error.what();
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        EXPECT_NE(message.find(file.string()), std::string::npos) << message;
        EXPECT_NE(message.find(reason), std::string::npos) << test << ": " << message;
    }
}

TEST(GltfLights, MalformedLightDataIsRejected) {
    const std::string node = R"(,
  {"extensions": {"KHR_lights_punctual": {"light": 0}}})";
    auto one = [&](const std::string& light) {
        return with_lights("[" + light + "]", node, "[0, 1]");
    };
    expect_rejected("Type", one(R"({"type": "area"})"), "type 'area'");
    expect_rejected("NoType", one(R"({"intensity": 2})"), "type");
    expect_rejected("TypeKind", one(R"({"type": 3})"), "type");
    expect_rejected("ColorSize", one(R"({"type": "point", "color": [1, 1]})"), "3 components");
    expect_rejected("ColorRange", one(R"({"type": "point", "color": [1, 1.5, 1]})"), "[0, 1]");
    expect_rejected("ColorKind", one(R"({"type": "point", "color": [1, "red", 1]})"), "color");
    expect_rejected("Intensity", one(R"({"type": "point", "intensity": -1})"), "intensity");
    expect_rejected("IntensityKind", one(R"({"type": "point", "intensity": "bright"})"),
                    "intensity must be a number");
    expect_rejected("RangeZero", one(R"({"type": "point", "range": 0})"), "range");
    expect_rejected("RangeKind", one(R"({"type": "point", "range": "far"})"), "range");
    expect_rejected(
        "SpotOrder",
        one(R"({"type": "spot", "spot": {"innerConeAngle": 0.5, "outerConeAngle": 0.4}})"),
        "cone angles");
    expect_rejected("SpotWide", one(R"({"type": "spot", "spot": {"outerConeAngle": 2.0}})"),
                    "cone angles");
    expect_rejected("SpotKind", one(R"({"type": "spot", "spot": [0.1, 0.2]})"), "spot");
    expect_rejected("LightsKind", with_lights(R"({"type": "point"})", node, "[0, 1]"), "lights");
    expect_rejected("NodeIndex",
                    with_lights(R"([{"type": "point"}])", R"(,
  {"extensions": {"KHR_lights_punctual": {"light": 4}}})",
                                "[0, 1]"),
                    "light 4 which does not exist");
    expect_rejected("NodeIndexKind",
                    with_lights(R"([{"type": "point"}])", R"(,
  {"extensions": {"KHR_lights_punctual": {"light": "sun"}}})",
                                "[0, 1]"),
                    "light");
    expect_rejected("NodeNoIndex",
                    with_lights(R"([{"type": "point"}])", R"(,
  {"extensions": {"KHR_lights_punctual": {}}})",
                                "[0, 1]"),
                    "light");
}

TEST(GltfEmissiveStrength, MalformedStrengthIsRejected) {
    auto with_strength = [](const std::string& value) {
        std::string file = test::one_triangle_gltf(R"("mesh": 0)");
        file = replace(file, R"("indices": 1})", R"("indices": 1, "material": 0})");
        return replace(file, R"({"asset": {"version": "2.0"},)",
                       R"({"asset": {"version": "2.0"}, "materials": [{"emissiveFactor": [1, 1, 1],
 "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": )" +
                           value + "}}}],");
    };
    expect_rejected("StrengthNegative", with_strength("-2"), "emissiveStrength");
    expect_rejected("StrengthKind", with_strength(R"("strong")"), "emissiveStrength");
}

}  // namespace
}  // namespace bvhsim::scene
