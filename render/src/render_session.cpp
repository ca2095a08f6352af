#include "bvhsim/render/render_session.h"

#include <utility>

namespace bvhsim::render {

std::unique_ptr<RenderSession> open_render_session(
    std::unique_ptr<traversal::TraversalBackend> backend, const std::string& scene,
    unsigned threads, bool area_weighted, const scene::ViewRequest& view, float aspect) {
    auto session = std::make_unique<RenderSession>();
    session->backend = std::move(backend);
    session->prepared = bvh::prepare_scene(scene, view, aspect);
    RenderContext& c = session->context;
    c.scene = &session->prepared.scene;
    c.image = &session->prepared.build.image;
    c.backend = session->backend.get();
    c.scene_size = session->prepared.size;
    c.threads = threads;
    if (area_weighted) c.area_sampler = make_area_sampler(*c.scene, *c.image);
    return session;
}

}  // namespace bvhsim::render
