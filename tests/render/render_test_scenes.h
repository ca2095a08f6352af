// Small scenes with closed-form answers for the renderer tests, and a render helper (timed or
// not).
#pragma once

#include <map>
#include <memory>
#include <string>

#include "bvhsim/bvh/build_bvh.h"
#include "bvhsim/render/renderers.h"
#include "bvhsim/scene/builtin_scenes.h"

namespace bvhsim::render::test {

struct TestScene {
    scene::Scene scene;
    bvh::BvhImage image;
    float size = 1.0f;
};

/// Adds an axis-aligned quad (two triangles) from `corner` spanned by edges `u` and `v`.
inline void add_quad(scene::Scene& s, glm::vec3 corner, glm::vec3 u, glm::vec3 v,
                     uint32_t material) {
    const auto base = static_cast<uint32_t>(s.positions.size());
    for (glm::vec3 p : {corner, corner + u, corner + u + v, corner + v}) {
        s.positions.push_back(p);
        s.normals.push_back(glm::vec3(0.0f));
        s.uvs.push_back(glm::vec2(0.0f));
    }
    s.triangles.push_back({base, base + 1, base + 2});
    s.triangles.push_back({base, base + 2, base + 3});
    s.triangle_materials.push_back(material);
    s.triangle_materials.push_back(material);
}

/// A closed unit-ish box [-1, 1]^3 (each face split into n x n quads), camera at the centre.
inline scene::Scene closed_box(float albedo, glm::vec3 emission, int n = 4) {
    scene::Scene s;
    s.name = "closed box";
    scene::Material m;
    m.base_color_factor = glm::vec4(glm::vec3(albedo), 1.0f);
    m.metallic = 0.0f;
    m.roughness = 1.0f;
    m.emissive_factor = emission;
    s.materials.push_back(m);
    const float step = 2.0f / static_cast<float>(n);
    for (int axis = 0; axis < 3; ++axis) {
        glm::vec3 u(0.0f), v(0.0f);
        u[(axis + 1) % 3] = step;
        v[(axis + 2) % 3] = step;
        for (float side : {-1.0f, 1.0f})
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j) {
                    glm::vec3 corner(-1.0f);
                    corner[axis] = side;
                    corner += static_cast<float>(i) * u + static_cast<float>(j) * v;
                    add_quad(s, corner, u, v, 0);
                }
    }
    s.camera.position = glm::vec3(0.0f, 0.0f, 0.3f);
    s.camera.look_direction = glm::vec3(0.0f, 0.0f, -1.0f);
    s.camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
    s.camera.vertical_fov_degrees = 60.0f;
    return s;
}

/// A large floor (y = 0, 200 x 200) seen from above: nothing can occlude it.
inline scene::Scene open_floor() {
    scene::Scene s;
    s.name = "open floor";
    s.materials.push_back(scene::Material{});
    for (int i = -5; i < 5; ++i)
        for (int j = -5; j < 5; ++j)
            add_quad(s, {20.0f * i, 0.0f, 20.0f * j}, {0.0f, 0.0f, 20.0f}, {20.0f, 0.0f, 0.0f}, 0);
    s.camera.position = glm::vec3(0.0f, 2.0f, 0.0f);
    s.camera.look_direction = glm::vec3(0.0f, -1.0f, 0.0f);
    s.camera.up = glm::vec3(0.0f, 0.0f, -1.0f);
    s.camera.vertical_fov_degrees = 60.0f;
    return s;
}

inline std::unique_ptr<TestScene> build(scene::Scene s) {
    auto t = std::make_unique<TestScene>();
    t->scene = std::move(s);
    scene::check_scene(t->scene);
    t->image = bvh::build_bvh(t->scene).image;
    t->size = glm::length(scene::scene_bounds(t->scene).extent());
    return t;
}

inline const TestScene& builtin(const std::string& name) {
    static std::map<std::string, std::unique_ptr<TestScene>> cache;
    auto& entry = cache[name];
    if (!entry) entry = build(scene::find_builtin_scene(name)->generate());
    return *entry;
}

/// The timing model's part of a test render: the configuration (none: untimed), the density
/// rule, the frame the rule's tiles are cut from (small: a fast test), the rays a tile frame
/// traces at once and where the renders of one comparison share their tile frame.
struct TimedSetup {
    const timing::TimingConfig* config = nullptr;
    traversal::TimingDensity density = traversal::TimingDensity::kFrame;
    size_t density_frame_pixels = 128 * 72;
    size_t tile_piece_rays = 65536;
    std::shared_ptr<TileTimingCache> tile_cache = {};
};

inline RenderResult render_on(const TestScene& t, const std::string& backend_name,
                              const RenderSettings& settings, unsigned threads = 0,
                              const TimedSetup& timed = {}) {
    static std::map<std::string, std::unique_ptr<traversal::TraversalBackend>> backends;
    auto& backend = backends[backend_name + std::to_string(threads)];
    if (!backend) backend = traversal::make_backend(backend_name, threads);
    RenderContext context;
    context.scene = &t.scene;
    context.image = &t.image;
    context.backend = backend.get();
    context.scene_size = t.size;
    context.threads = threads;
    context.timing = timed.config;
    context.density = timed.density;
    context.density_frame_pixels = timed.density_frame_pixels;
    context.tile_piece_rays = timed.tile_piece_rays;
    context.tile_cache = timed.tile_cache;
    return render(context, settings);
}

}  // namespace bvhsim::render::test
