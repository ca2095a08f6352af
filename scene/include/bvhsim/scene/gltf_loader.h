// gltf_loader.h: glTF 2.0 (.gltf and .glb) to a Scene, through tinygltf (docs/architecture.md §1,
// docs/architecture.md §6).
//
// Loads the default scene (or scene 0): every mesh primitive of mode TRIANGLES (others are
// skipped with a warning), node transforms (matrix or TRS) applied down the hierarchy,
// indexed and non-indexed geometry, POSITION, NORMAL, TEXCOORD_0, metallic-roughness
// materials, images decoded by OpenImageIO, and every perspective camera (Scene::file_cameras;
// the first is the scene's camera, else a framing in which the geometry fills the image). A
// malformed file throws std::runtime_error with one line:
// "<file>: <problem>".
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "bvhsim/scene/scene.h"

namespace bvhsim::scene {

struct GltfLoadOptions {
    /// Receives each one-line warning (a skipped primitive, an unused camera type, ...).
    /// Empty: warnings go to stderr as "bvhsim: warning: <file>: <message>".
    std::function<void(const std::string&)> warn;
};

/// Loads a .gltf or .glb file (told apart by the binary header's magic, not the extension).
Scene load_gltf(const std::filesystem::path& file, const GltfLoadOptions& options = {});

}  // namespace bvhsim::scene
