#include "render_session.h"

#include <stdexcept>
#include <utility>

#include "cli_args.h"

namespace bvhsim::cli {

std::unique_ptr<RenderSession> open_render_session(const std::string& scene,
                                                   const std::string& backend, unsigned threads,
                                                   bool area_weighted, const ViewRequest& view,
                                                   float aspect) {
    std::unique_ptr<traversal::TraversalBackend> made;
    try {
        made = traversal::make_backend(backend, threads);
    } catch (const std::invalid_argument& error) {
        throw UsageError("--backend: " + std::string(error.what()));
    }
    return render::open_render_session(std::move(made), scene, threads, area_weighted, view,
                                       aspect);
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
