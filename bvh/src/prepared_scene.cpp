#include "bvhsim/bvh/prepared_scene.h"

#include "bvhsim/scene/scene_source.h"

namespace bvhsim::bvh {

PreparedScene prepare_scene(const std::string& name_or_path, const scene::ViewRequest& view,
                            float aspect, const NodeFormat& format, bool coverage_table) {
    PreparedScene prepared;
    prepared.scene = scene::load_scene(name_or_path);
    prepared.view = scene::apply_view(prepared.scene, view, aspect);
    BuildConfig config;
    config.format = format;
    config.coverage_table = coverage_table;
    prepared.build = build_bvh(prepared.scene, config);
    prepared.size = glm::length(scene::scene_bounds(prepared.scene).extent());
    return prepared;
}

}  // namespace bvhsim::bvh
