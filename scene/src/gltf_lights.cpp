// gltf_lights.cpp: KHR_lights_punctual lights, placed by the nodes that refer to them, and the
// KHR_materials_emissive_strength multiplier. Both extensions' READMEs are cited by section
// ("Khronos glTF extension KHR_lights_punctual", "... KHR_materials_emissive_strength").
#include <cmath>
#include <stdexcept>
#include <string>

#include <tiny_gltf.h>
#include <glm/gtc/constants.hpp>

#include "gltf_internal.h"

namespace bvhsim::scene::gltf {

namespace {

constexpr const char* kLightsExtension = "KHR_lights_punctual";
constexpr const char* kEmissiveStrengthExtension = "KHR_materials_emissive_strength";

[[noreturn]] void bad_light(std::size_t index, const std::string& why) {
    throw std::runtime_error(std::string(kLightsExtension) + " light " + std::to_string(index) +
                             ": " + why);
}

LightType light_type(const std::string& type, std::size_t index) {
    // README "Light Types": exactly these three.
    if (type == "point") return LightType::kPoint;
    if (type == "spot") return LightType::kSpot;
    if (type == "directional") return LightType::kDirectional;
    bad_light(index, "type '" + type + "' is not point, spot or directional");
}

// README "Light Shared Properties": color is linear RGB in [0, 1] (default white), intensity
// is candela (point, spot) or lux (directional), default 1; range > 0 when given (0 here
// means undefined, i.e. infinite, which is what tinygltf stores for a missing range).
void convert_shared(const tinygltf::Light& source, std::size_t index, PunctualLight& light) {
    if (!source.color.empty()) {
        if (source.color.size() != 3) bad_light(index, "color must have 3 components");
        for (int c = 0; c < 3; ++c) {
            const double value = source.color[c];
            if (!(value >= 0.0 && value <= 1.0))
                bad_light(index, "color components must be in [0, 1]");
            light.color[c] = static_cast<float>(value);
        }
    }
    if (!(source.intensity >= 0.0) || !std::isfinite(source.intensity))
        bad_light(index, "intensity must be a finite number >= 0");
    light.intensity = static_cast<float>(source.intensity);
    if (!(source.range >= 0.0) || !std::isfinite(source.range))
        bad_light(index, "range must be a finite number > 0");
    light.range = static_cast<float>(source.range);
}

// README "Spot": 0 <= innerConeAngle < outerConeAngle <= pi/2 (defaults 0 and pi/4).
void convert_spot(const tinygltf::SpotLight& spot, std::size_t index, PunctualLight& light) {
    const double inner = spot.innerConeAngle, outer = spot.outerConeAngle;
    if (!(inner >= 0.0 && inner < outer && outer <= glm::half_pi<double>() + 1e-9))
        bad_light(index,
                  "spot cone angles must satisfy 0 <= innerConeAngle < outerConeAngle "
                  "<= pi/2");
    light.inner_cone_radians = static_cast<float>(inner);
    light.outer_cone_radians = static_cast<float>(std::min(outer, glm::half_pi<double>()));
}

PunctualLight convert_light(const tinygltf::Light& source, std::size_t index) {
    PunctualLight light;
    light.type = light_type(source.type, index);
    convert_shared(source, index, light);
    if (light.type == LightType::kSpot) convert_spot(source.spot, index, light);
    return light;
}

// The light index a node's KHR_lights_punctual object names, or -1 (README "Adding Light
// Instances to Nodes": {"extensions": {"KHR_lights_punctual": {"light": N}}}).
int node_light(const tinygltf::Model& model, int node) {
    const auto& extensions = model.nodes[node].extensions;
    const auto found = extensions.find(kLightsExtension);
    if (found == extensions.end()) return -1;
    const tinygltf::Value& object = found->second;
    if (!object.IsObject() || !object.Has("light") || !object.Get("light").IsNumber())
        throw std::runtime_error("node " + std::to_string(node) + ": " + kLightsExtension +
                                 " needs a light index");
    const double index = object.Get("light").GetNumberAsDouble();
    if (!(index >= 0.0) || index != std::floor(index) ||
        index >= static_cast<double>(model.lights.size()))
        throw std::runtime_error("node " + std::to_string(node) + " refers to light " +
                                 std::to_string(static_cast<long long>(index)) +
                                 " which does not exist (" + std::to_string(model.lights.size()) +
                                 " lights)");
    return static_cast<int>(index);
}

// README "Adding Light Instances to Nodes": the light sits at the node's origin and points down
// its local -Z; the node's scale moves it but does not change range or intensity.
bool place(const NodeInstance& instance, PunctualLight& light) {
    const glm::dvec3 direction = glm::dmat3(instance.world) * glm::dvec3(0.0, 0.0, -1.0);
    const double length = glm::length(direction);
    if (!(length > 0.0) || !std::isfinite(length)) return false;
    light.position = glm::vec3(instance.world[3]);
    light.direction = glm::vec3(direction / length);
    return true;
}

}  // namespace

std::vector<PunctualLight> find_lights(const tinygltf::Model& model,
                                       const std::vector<NodeInstance>& nodes, const Warn& warn) {
    std::vector<PunctualLight> defined;
    for (std::size_t i = 0; i < model.lights.size(); ++i)
        defined.push_back(convert_light(model.lights[i], i));
    std::vector<PunctualLight> placed;
    for (const NodeInstance& instance : nodes) {
        const int index = node_light(model, instance.node);
        if (index < 0) continue;
        PunctualLight light = defined[static_cast<std::size_t>(index)];
        if (!place(instance, light)) {
            warn("light node " + std::to_string(instance.node) +
                 " has a degenerate transform; its light is skipped");
            continue;
        }
        placed.push_back(light);
    }
    return placed;
}

float emissive_strength(const tinygltf::Material& material, const std::string& where) {
    const auto found = material.extensions.find(kEmissiveStrengthExtension);
    if (found == material.extensions.end()) return 1.0f;
    // README "Extending Materials": emissiveStrength, a number >= 0, default 1.
    const tinygltf::Value& object = found->second;
    if (!object.IsObject()) throw std::runtime_error(where + ": emissive strength not an object");
    if (!object.Has("emissiveStrength")) return 1.0f;
    const tinygltf::Value& value = object.Get("emissiveStrength");
    const double strength = value.IsNumber() ? value.GetNumberAsDouble() : -1.0;
    if (!(strength >= 0.0) || !std::isfinite(strength))
        throw std::runtime_error(where + ": " + kEmissiveStrengthExtension +
                                 ".emissiveStrength must be a finite number >= 0");
    return static_cast<float>(strength);
}

}  // namespace bvhsim::scene::gltf
