#include "render_session.h"

#include <stdexcept>
#include <utility>

#include "cli_args.h"

namespace bvhsim::cli {

std::unique_ptr<RenderSession> open_render_session(const std::string& scene,
                                                   const std::string& backend, unsigned threads,
                                                   bool area_weighted, const ViewRequest& view,
                                                   float aspect, const bvh::NodeFormat& format,
                                                   bool coverage_table) {
    std::unique_ptr<traversal::TraversalBackend> made;
    try {
        made = traversal::make_backend(backend, threads);
    } catch (const std::invalid_argument& error) {
        throw UsageError("--backend: " + std::string(error.what()));
    }
    return render::open_render_session(std::move(made), scene, threads, area_weighted, view, aspect,
                                       format, coverage_table);
}

}  // namespace bvhsim::cli
