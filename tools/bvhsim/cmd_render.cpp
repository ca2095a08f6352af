// bvhsim render: the exact render, the LOD render with the same random numbers, and the noise
// floor (exact with another seed), written as one directory of images and stats.json
// (docs/cli.md; render/render_report.h lists the files and keys).
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "bvh_format_options.h"
#include "bvhsim/render/output_dir.h"
#include "bvhsim/render/render_report.h"
#include "bvhsim/scene/builtin_scenes.h"
#include "cli_args.h"
#include "reference_options.h"
#include "render_options.h"
#include "render_session.h"
#include "timing_setup.h"
#include "view_options.h"

namespace bvhsim::cli {
namespace {

void print_summary(const nlohmann::ordered_json& stats) {
    auto value = [](const nlohmann::ordered_json& v) {
        return v.is_number() ? std::to_string(v.get<double>()) : std::string("n/a");
    };
    const auto& e = stats["exact"];
    const auto& l = stats["lod"];
    std::printf("%s, %s, T = %s deg: %llu rays\n", stats["scene"].get<std::string>().c_str(),
                stats["settings"]["mode"].get<std::string>().c_str(),
                value(stats["settings"]["angle_degrees"]).c_str(),
                l["rays"].get<unsigned long long>());
    std::printf(
        "  fetches   exact %llu  lod %llu (box %llu, tri %llu, range %llu)  relative %.4f\n",
        e["fetches"].get<unsigned long long>(), l["fetches"].get<unsigned long long>(),
        l["box_fetches"].get<unsigned long long>(), l["tri_fetches"].get<unsigned long long>(),
        l["range_fetches"].get<unsigned long long>(), stats["relative"]["fetches"].get<double>());
    std::printf("  traversal exact %.3f s  lod %.3f s  relative %.4f\n",
                e["traversal_seconds"].get<double>(), l["traversal_seconds"].get<double>(),
                stats["relative"]["traversal_seconds"].get<double>());
    if (e["cycles"].is_number()) {
        std::printf("  cycles    exact %llu  lod %llu  relative %.4f  (gpu scale %s)\n",
                    e["cycles"].get<unsigned long long>(), l["cycles"].get<unsigned long long>(),
                    stats["relative"]["cycles"].get<double>(),
                    value(stats["timing"]["gpu_scale"]).c_str());
        std::printf("  regime    exact %s\n            lod   %s\n", e["regime"].dump().c_str(),
                    l["regime"].dump().c_str());
    }
    if (stats["settings"].contains("environment"))
        std::printf("  lighting  %s punctual lights, %s emissive triangles, environment %s%s\n",
                    stats["lights"]["punctual"].dump().c_str(),
                    stats["lights"]["emissive_triangles"].dump().c_str(),
                    stats["settings"]["environment"].get<std::string>().c_str(),
                    stats["settings"]["default_sky"].get<bool>() ? " (the default sky)" : "");
    if (stats.contains("sensitivity"))
        std::printf("  band      %s\n", stats["sensitivity"]["relative_cycles"].dump().c_str());
    for (const char* key : {"error", "noise_floor"}) {
        const auto& m = stats[key];
        std::printf("  %-11s rmse %s  relmse %s (eps %s)  flip %s\n", key, value(m["rmse"]).c_str(),
                    value(m["relmse"]).c_str(), value(m["relmse_eps"]).c_str(),
                    value(m["flip_mean"]).c_str());
    }
    if (stats.contains("vs_reference")) {
        const auto& ref = stats["reference"];
        std::printf("  reference %d spp, seed %u, key %s (%s)\n", ref["spp"].get<int>(),
                    ref["seed"].get<unsigned>(), ref["key"].get<std::string>().c_str(),
                    ref["reused"].get<bool>() ? "reused from the cache" : "rendered");
        auto line = [&](const char* name, const nlohmann::ordered_json& m) {
            std::printf("  %-11s rmse %s  relmse %s  flip %s  mean_bias %s\n", name,
                        value(m["rmse"]).c_str(), value(m["relmse"]).c_str(),
                        value(m["flip_mean"]).c_str(), value(m["mean_bias"]).c_str());
        };
        line("exact/ref", stats["vs_reference"]["exact"]);
        line("lod/ref", stats["vs_reference"]["lod"]);
        if (stats.contains("lod_bias")) line("lod_bias", stats["lod_bias"]);
    }
    for (const auto& warning : stats["warnings"])
        std::fprintf(stderr, "warning: %s\n", warning.get<std::string>().c_str());
}

}  // namespace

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

    render::RenderSettings settings = render_settings_from(options);
    try {
        settings.mode = render::parse_mode(options.get("mode"));
        settings.policy.angle_degrees = static_cast<float>(options.get_double("angle"));
        traversal::check_policy(settings.policy);
        settings.policy.accept = lod_policy_from(options);
    } catch (const std::invalid_argument& error) {
        throw UsageError(error.what());
    }
    resolve_ao_length(options.get("ao-length"), 1.0f);  // validates before any work
    const unsigned threads = threads_from(options);
    const ReferenceOptions reference_options = reference_options_from(options, settings);
    const auto timing_config = timing_from(options);  // a bad config fails before any work
    const traversal::TimingDensity density = timing_density_from(options);
    const ViewRequest view = view_request_from(options);
    const bvh::NodeFormat format = bvh_format_from(options);
    render::StagedDirectory staging(options.get("out"));

    const auto session = open_render_session(
        options.get("scene"), options.get("backend"), threads, settings.area_weighted, view,
        static_cast<float>(settings.width) / static_cast<float>(settings.height), format,
        settings.policy.accept.reads_coverage());
    session->timing = timing_config;
    if (session->timing) session->context.timing = &*session->timing;
    session->context.density = density;
    if (session->timing && options.flag_set("sensitivity")) {
        session->sensitivity = timing::sensitivity_variants(*session->timing);
        if (settings.policy.accept.extra_test_cycles() > 0)
            timing::add_policy_cycle_variants(session->sensitivity, *session->timing);
    }
    settings.ao_length = resolve_ao_length(options.get("ao-length"), session->prepared.size);
    const bool lit = scene::has_light(session->prepared.scene);
    settings.environment = render::resolve_environment(settings.environment, lit);
    if (settings.mode == render::RenderMode::kPt && settings.environment.default_sky)
        std::fprintf(stderr, "bvhsim render: warning: %s\n",
                     render::default_sky_warning(options.get("scene")).c_str());
    const render::RenderSettings exact = render::exact_settings(settings);
    render::RenderSettings noise = exact;
    noise.seed = render::noise_floor_seed(settings.seed);

    ProgressBar bar("render");
    const ReferenceOptions& ro = reference_options;
    const double total =
        ro.enabled() ? 4.0 + 2.0 * (ro.seeds - 1) + (ro.bias_spp > 0 ? 1.0 : 0.0) : 3.0;
    const render::RenderResult exact_result =
        render_with_progress(*session, exact, bar, "exact", 0, total);
    render::require_lit(exact_result.image, "exact");  // before the other renders
    const render::RenderResult lod_result =
        render_with_progress(*session, settings, bar, "lod", 1, total);
    const render::RenderResult noise_result =
        render_with_progress(*session, noise, bar, "noise floor", 2, total, false);
    std::optional<render::Reference> reference;
    std::vector<render::RenderResult> exact_more, lod_more;
    std::optional<render::RenderResult> bias;
    render::ReferenceInputs reference_in;
    if (ro.enabled()) {
        reference = obtain_reference(*session, exact, ro, bar, "reference", 3, total);
        render::require_lit(reference->image, "reference");
        double done = 4;
        exact_more = render_repetitions(*session, exact, ro.seeds, bar, "exact", done, total);
        lod_more = render_repetitions(*session, settings, ro.seeds, bar, "lod", done, total);
        if (ro.bias_spp > 0) {
            render::RenderSettings bias_settings = settings;
            bias_settings.spp = ro.bias_spp;
            bias = render_untimed(*session, bias_settings, bar, "lod bias", done, total);
        }
        reference_in =
            reference_inputs(*reference, settings.mode, exact_result, exact_more, lod_result,
                             lod_more, bias ? &bias->image : nullptr, ro.bias_spp);
    }

    render::RenderComparison comparison;
    comparison.scene = options.get("scene");
    comparison.triangles = session->prepared.scene.triangle_count();
    comparison.bvh_format = bvh::format_name(format);
    comparison.backend = session->backend->name();
    comparison.settings = settings;
    comparison.noise_seed = noise.seed;
    comparison.exact = &exact_result;
    comparison.lod = &lod_result;
    comparison.noise = &noise_result;
    comparison.view = view_json(session->prepared.view);
    if (!session->sensitivity.empty()) comparison.sensitivity = &session->sensitivity;
    comparison.area_sampler_bytes =
        session->context.area_sampler ? session->context.area_sampler->memory_bytes() : 0;
    if (ro.enabled()) comparison.reference = &reference_in;
    render::count_lights(session->prepared.scene, comparison);
    const auto stats = render::write_render_report(comparison, staging.path());
    // Standard output first and checked: when it fails, the directory is not put in place;
    // "written to" only once it is.
    if (options.flag_set("json"))
        std::cout << stats.dump(2) << '\n';
    else
        print_summary(stats);
    output::check_stdout();
    staging.commit();
    if (!options.flag_set("json")) std::printf("  written to %s\n", staging.target().c_str());
    return 0;
}

}  // namespace bvhsim::cli
