// scene_source.h: what `--scene S` means (docs/cli.md): a built-in name or a glTF path.
#pragma once

#include <string_view>

#include "bvhsim/scene/scene.h"

namespace bvhsim::scene {

/// A built-in scene by name, else a .gltf/.glb file. Throws std::invalid_argument for an
/// unknown name that is not an existing file, std::runtime_error for a malformed file.
Scene load_scene(std::string_view name_or_path);

}  // namespace bvhsim::scene
