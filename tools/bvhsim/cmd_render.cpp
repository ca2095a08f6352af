// bvhsim render: the exact render, the LOD render with the same random numbers, and the noise
// floor (exact with another seed), written as one directory of images and stats.json
// (docs/cli.md; render/render_report.h lists the files and keys). The renders are one
// comparison's plan (render/comparison_plan.h).
#include <cstdio>

#include "bvh_format_options.h"
#include "bvhsim/render/comparison_run.h"
#include "bvhsim/render/output_dir.h"
#include "bvhsim/scene/builtin_scenes.h"
#include "reference_options.h"
#include "render_options.h"
#include "render_session.h"
#include "render_summary.h"
#include "timing_setup.h"
#include "view_options.h"

namespace bvhsim::cli {

int run_render(Args args) {
    OptionParser options("render", "--scene S --mode ao|pt --angle T --out DIR [options]");
    options
        .value("scene", "S", "built-in scene name or .gltf/.glb path",
               std::string(scene::kDefaultSceneName))
        .value("mode", "M", "ao (ambient occlusion) or pt (path tracing)", "ao")
        .value("angle", "T", "LOD cone half-angle T in degrees, 0..80 (0 = exact)", "30")
        .value("ao-length", "L", "AO ray length in scene units, or auto (0.1 x scene diagonal)",
               "auto")
        .value("out", "DIR", "output directory (replaced when it holds an earlier render)",
               "out/render");
    add_render_options(options);
    add_lod_policy_option(options);
    add_view_options(options);
    add_bvh_format_options(options);
    add_reference_options(options);
    options.flag("json", "print stats.json on stdout instead of the summary");
    if (!options.parse(args)) return 0;

    render::ComparisonRequest request;
    request.lod = lone_render_settings_from(options);
    const ReferenceOptions reference = reference_options_from(options, request.lod);
    const auto timing_config = timing_from(options);  // a bad config fails before any work
    const traversal::TimingDensity density = timing_density_from(options);
    const ViewRequest view = view_request_from(options);
    const bvh::NodeFormat format = bvh_format_from(options);
    render::StagedDirectory staging(options.get("out"));

    const std::string scene = options.get("scene");
    const auto session = open_render_session(
        scene, options.get("backend"), threads_from(options), request.lod.area_weighted, view,
        static_cast<float>(request.lod.width) / static_cast<float>(request.lod.height), format,
        request.lod.policy.accept.reads_coverage());
    render::set_timing(*session, timing_config, density, options.flag_set("sensitivity"),
                       request.lod.policy.accept.extra_test_cycles() > 0);
    settle_for_scene(request.lod, options, *session);

    ProgressBar bar("render");
    render::RenderReport report;
    std::string summary;  // of the typed renders, which live only while `compared` runs
    render::ComparisonCallbacks callbacks;
    callbacks.session_for = [&](size_t) -> const RenderSession& { return *session; };
    callbacks.compared = [&](size_t, const render::ComparisonRenders& renders) {
        const render::RenderComparison comparison = render::comparison_of(*session, scene, renders);
        report = render::write_render_report(comparison, staging.path());
        summary = render_summary(comparison, report.errors);
    };
    render::run_comparisons(
        render::plan_comparisons({request}, reference, render::PlanLayout::kAlone), reference, bar,
        callbacks);
    // Standard output first and checked: when it fails, the directory is not put in place;
    // "written to" only once it is.
    print_render_result(report.stats, summary, options.flag_set("json"));
    output::check_stdout();
    staging.commit();
    if (!options.flag_set("json")) std::printf("  written to %s\n", staging.target().c_str());
    return 0;
}

}  // namespace bvhsim::cli
