#include "bvhsim/render/render_session.h"

#include <utility>

namespace bvhsim::render {

std::unique_ptr<RenderSession> open_render_session(
    std::unique_ptr<traversal::TraversalBackend> backend, const std::string& scene,
    unsigned threads, bool area_weighted, const scene::ViewRequest& view, float aspect,
    const bvh::NodeFormat& format, bool coverage_table) {
    auto session = std::make_unique<RenderSession>();
    session->backend = std::move(backend);
    session->prepared = bvh::prepare_scene(scene, view, aspect, format, coverage_table);
    session->format = format;
    RenderContext& c = session->context;
    c.scene = &session->prepared.scene;
    c.image = &session->prepared.build.image;
    c.backend = session->backend.get();
    c.scene_size = session->prepared.size;
    c.threads = threads;
    c.tile_cache = std::make_shared<TileTimingCache>();
    if (area_weighted) c.area_sampler = make_area_sampler(*c.scene, *c.image);
    return session;
}

void set_timing(RenderSession& session, const std::optional<timing::TimingConfig>& timing,
                traversal::TimingDensity density, bool sensitivity, bool policy_cycles_vary) {
    session.timing = timing;
    session.context.timing = session.timing ? &*session.timing : nullptr;
    session.context.density = density;
    session.sensitivity.clear();
    if (!session.timing || !sensitivity) return;
    session.sensitivity = timing::sensitivity_variants(*session.timing);
    if (policy_cycles_vary) timing::add_policy_cycle_variants(session.sensitivity, *session.timing);
}

RenderResult render_context_with_progress(const RenderContext& context,
                                          const RenderSettings& settings, Progress& progress,
                                          const std::string& label, double done_before,
                                          double total) {
    progress.set_label(label);
    return render(context, settings, [&](int done, int passes) {
        progress.update(done_before + static_cast<double>(done) / passes, total);
    });
}

RenderResult render_with_progress(const RenderSession& session, const RenderSettings& settings,
                                  Progress& progress, const std::string& label, double done_before,
                                  double total, bool band) {
    RenderContext context = session.context;
    context.sensitivity = band && !session.sensitivity.empty() ? &session.sensitivity : nullptr;
    return render_context_with_progress(context, settings, progress, label, done_before, total);
}

}  // namespace bvhsim::render
