// environment.h: the light that reaches a path from infinitely far away, gathered by the rays
// that escape the scene (docs/traversal.md §5). A uniform sky, a lat-long HDR image, or none;
// "auto" (the default) is none when the scene has a light of its own and the default sky
// (radiance 1, 1, 1) when it has none, so a glTF asset without lights renders as a viewer
// shows it while the built-in scenes, which carry their emitters, render as they always did.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "bvhsim/scene/scene.h"

namespace bvhsim::render {

enum class EnvironmentKind { kAuto, kNone, kUniform, kImage };

/// The default sky's radiance (in the renderer's unit, docs/traversal.md §5).
inline constexpr glm::vec3 kDefaultSkyRadiance{1.0f, 1.0f, 1.0f};

/// A lat-long (equirectangular) radiance image: column u = 0.5 + atan2(x, -z) / 2 pi (the
/// centre column looks down -Z), row v = acos(y) / pi (the top row is +Y, glTF's up).
struct EnvironmentImage {
    int width = 0, height = 0;
    std::vector<glm::vec3> texels;  ///< linear radiance, rows top to bottom
    std::string file;               ///< as given on the command line
    std::string fingerprint;        ///< of the texels, 16 hex digits (cache keys)
};

struct Environment {
    EnvironmentKind kind = EnvironmentKind::kAuto;
    glm::vec3 radiance = kDefaultSkyRadiance;       ///< kUniform
    std::shared_ptr<const EnvironmentImage> image;  ///< kImage
    /// kAuto resolved to the default sky because the scene has no light.
    bool default_sky = false;
};

/// `--environment`: "auto", "none", "uniform:R,G,B" (finite, >= 0) or an .hdr/.exr file
/// (read now, through OpenImageIO). Throws std::invalid_argument with one line.
Environment parse_environment(const std::string& text);

/// What kAuto means for a scene that has a light of its own or not (scene::has_light): none,
/// or the default sky; other kinds are returned as given.
Environment resolve_environment(const Environment& requested, bool scene_has_light);

/// The radiance arriving from direction `direction` (unit, pointing away from the scene).
/// kAuto must be resolved first (it counts as none here).
glm::vec3 environment_radiance(const Environment& environment, glm::vec3 direction);

/// "auto", "none", "uniform" or "image".
const char* environment_kind_name(EnvironmentKind kind);

/// The warning for a scene that has no light at all and gets the default sky.
std::string default_sky_warning(const std::string& scene_name);

}  // namespace bvhsim::render
