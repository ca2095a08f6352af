// prepared_scene.h: a scene ready to trace: loaded by name or path, its camera pointed as a
// view request asks, and its BVH built into the node memory image.
#pragma once

#include <string>

#include "bvhsim/bvh/build_bvh.h"
#include "bvhsim/scene/scene.h"
#include "bvhsim/scene/view_request.h"

namespace bvhsim::bvh {

struct PreparedScene {
    scene::Scene scene;
    BvhBuild build;
    float size = 1.0f;  ///< the length of the scene bounds' diagonal
    scene::View view;   ///< the view scene.camera shows
};

/// Loads `name_or_path` (a built-in scene or a .gltf/.glb file), points its camera as `view`
/// asks for an image of `aspect` (width / height) and builds its BVH. A bad view fails before
/// the build (std::invalid_argument); a bad file fails as scene::load_scene does. `format`
/// picks the node formats (node_format.h); `coverage_table` builds the coverage table too
/// (BuildConfig::coverage_table: only the coverage LOD policy reads it).
PreparedScene prepare_scene(const std::string& name_or_path, const scene::ViewRequest& view = {},
                            float aspect = 16.0f / 9.0f, const NodeFormat& format = {},
                            bool coverage_table = false);

}  // namespace bvhsim::bvh
