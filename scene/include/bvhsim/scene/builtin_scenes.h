// builtin_scenes.h: the procedural scenes shipped with bvhsim (docs/architecture.md §1).
//
// Deterministic: a scene has the same bits on every run and machine with the same compiler
// (single-threaded fp32 code compiled without contraction). Each has a camera.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

#include "bvhsim/scene/scene.h"

namespace bvhsim::scene {

struct BuiltinScene {
    std::string_view name;
    std::string_view description;
    Scene (*generate)();
    bool large = false;  ///< millions of triangles: skipped by default in quick test runs
};

/// Every built-in scene; the first is the default ("courtyard").
std::span<const BuiltinScene> builtin_scenes();

/// nullptr when no built-in scene has that name.
const BuiltinScene* find_builtin_scene(std::string_view name);

/// The name of the scene the main job renders.
inline constexpr std::string_view kDefaultSceneName = "courtyard";

// The study scenes' generators, one file each (builtin_courtyard.cpp, builtin_loft.cpp,
// builtin_city.cpp), and the small test scenes', together in builtin_test_scenes.cpp.
Scene make_courtyard_scene();
Scene make_loft_scene();
Scene make_city_scene();
Scene make_cornell_scene();
Scene make_single_triangle_scene();
Scene make_torus_scene();
Scene make_leaves_scene();
Scene make_deep_scene();

}  // namespace bvhsim::scene
