// Loading a scene by name or path and building its node memory image, shared by the
// subcommands that trace rays.
#pragma once

#include <string>

#include "bvhsim/bvh/build_bvh.h"
#include "view_options.h"
#include "bvhsim/scene/scene.h"

namespace bvhsim::cli {

struct PreparedScene {
    scene::Scene scene;
    bvh::BvhBuild build;
    float size = 1.0f;  ///< the length of the scene bounds' diagonal
    scene::View view;   ///< the view scene.camera shows (view_options.h)
};

/// Loads `name_or_path` (a built-in scene or a .gltf/.glb file), points its camera as
/// `view` asks for an image of `aspect` (width / height) and builds its BVH.
PreparedScene prepare_scene(const std::string& name_or_path, const ViewRequest& view = {},
                            float aspect = 16.0f / 9.0f);

/// "a,b,c" -> numbers; throws UsageError naming the option.
std::vector<float> parse_number_list(const std::string& text, const std::string& option);

}  // namespace bvhsim::cli
