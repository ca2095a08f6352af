// builtin_scenes.cpp: the table of built-in scenes.
#include "bvhsim/scene/builtin_scenes.h"

namespace bvhsim::scene {

std::span<const BuiltinScene> builtin_scenes() {
    static const BuiltinScene table[] = {
        {"courtyard",
         "cloister: 12 trees of tiny leaves, bushes, ivy, two-storey arcades, clutter, lanterns "
         "and a sky panel, about 2.2 M triangles",
         make_courtyard_scene, true},
        {"loft", "furnished room, ceiling area light, torus, leaves, railing, shelf, blob, mirror",
         make_loft_scene},
        {"cornell", "Cornell box: coloured walls, ceiling light, two blocks", make_cornell_scene},
        {"single_triangle", "one triangle", make_single_triangle_scene},
        {"torus", "a metal torus over a floor, ceiling light", make_torus_scene},
        {"leaves", "a plant of 400 thin leaves over a floor", make_leaves_scene},
        {"deep", "400 nested triangles in a geometric series: a very deep BVH", make_deep_scene},
        {"city", "64 x 64 buildings under a sky panel, about 10 M triangles", make_city_scene,
         true},
    };
    return table;
}

const BuiltinScene* find_builtin_scene(std::string_view name) {
    for (const BuiltinScene& scene : builtin_scenes())
        if (scene.name == name) return &scene;
    return nullptr;
}

}  // namespace bvhsim::scene
