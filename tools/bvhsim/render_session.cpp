#include "render_session.h"

#include <stdexcept>

#include "cli_args.h"

namespace bvhsim::cli {

std::unique_ptr<RenderSession> open_render_session(const std::string& scene,
                                                   const std::string& backend, unsigned threads,
                                                   bool area_weighted, const ViewRequest& view,
                                                   float aspect) {
    auto session = std::make_unique<RenderSession>();
    try {
        session->backend = traversal::make_backend(backend, threads);
    } catch (const std::invalid_argument& error) {
        throw UsageError("--backend: " + std::string(error.what()));
    }
    session->prepared = prepare_scene(scene, view, aspect);
    render::RenderContext& c = session->context;
    c.scene = &session->prepared.scene;
    c.image = &session->prepared.build.image;
    c.backend = session->backend.get();
    c.scene_size = session->prepared.size;
    c.threads = threads;
    if (area_weighted) c.area_sampler = render::make_area_sampler(*c.scene, *c.image);
    return session;
}

render::RenderResult render_context_with_progress(const render::RenderContext& context,
                                                  const render::RenderSettings& settings,
                                                  ProgressBar& bar, const std::string& label,
                                                  double done_before, double total) {
    bar.set_label(label);
    return render::render(context, settings, [&](int done, int passes) {
        bar.update(done_before + static_cast<double>(done) / passes, total);
    });
}

render::RenderResult render_with_progress(const RenderSession& session,
                                          const render::RenderSettings& settings, ProgressBar& bar,
                                          const std::string& label, double done_before,
                                          double total, bool band) {
    render::RenderContext context = session.context;
    context.sensitivity = band && !session.sensitivity.empty() ? &session.sensitivity : nullptr;
    return render_context_with_progress(context, settings, bar, label, done_before, total);
}

}  // namespace bvhsim::cli
