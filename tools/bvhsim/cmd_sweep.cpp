// bvhsim sweep: a grid of scenes x views x modes x AO lengths x spps x angles, one row per LOD
// render,
// in one CSV and one JSON table (docs/cli.md). Each (scene, mode, AO length) renders its
// converged reference once (with --reference-spp; cached); each spp then renders the exact
// image and the noise floor once, and each angle the LOD image with the same random numbers.
// Every run also leaves a render directory (runs/<name>/: images and stats.json, as
// `bvhsim render` writes them) for the report's image sheets.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "bvhsim/render/output_dir.h"
#include "bvhsim/render/render_report.h"
#include "bvhsim/scene/builtin_scenes.h"
#include "cli_args.h"
#include "reference_render.h"
#include "render_options.h"
#include "render_session.h"
#include "sweep_table.h"
#include "timing_setup.h"
#include "view_options.h"

namespace bvhsim::cli {
namespace {

using Json = nlohmann::ordered_json;

std::vector<std::string> split_list(const std::string& text, const std::string& option) {
    std::vector<std::string> items;
    std::stringstream stream(text);
    for (std::string item; std::getline(stream, item, ',');) {
        if (item.empty()) throw UsageError("--" + option + " has an empty item: '" + text + "'");
        items.push_back(item);
    }
    if (items.empty()) throw UsageError("--" + option + " is empty");
    return items;
}

std::string number_label(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

// What every group of the grid shares.
struct SweepPlan {
    std::vector<float> angles;
    std::vector<int> spps;
    std::vector<render::ShadowCone> shadow_cones;  // of the path-tracing LOD renders
    bool spp_in_name = false;                      // --spps given: run names carry _S<spp>
    std::string view_label;                        // --views given: run names carry _V<view>
    ReferenceOptions reference;
    std::filesystem::path runs;
    std::string backend;
    double total = 0, done = 0;
};

// What the LOD renders of one spp compare against.
struct ExactRenders {
    const render::RenderResult* exact;
    const render::RenderResult* noise;
    const std::vector<render::RenderResult>* exact_more;
    uint32_t noise_seed;
    const Reference* reference;  // null without --reference-spp
};

std::string run_name(const std::string& scene, const render::RenderSettings& settings,
                     const SweepPlan& plan) {
    const bool ao = settings.mode == render::RenderMode::kAo;
    std::string name = std::filesystem::path(scene).stem().string() + plan.view_label + "_" +
                       render::mode_name(settings.mode);
    if (ao) name += "_L" + number_label(settings.ao_length);
    if (plan.spp_in_name) name += "_S" + std::to_string(settings.spp);
    name += "_T" + number_label(settings.policy.angle_degrees);
    if (!ao && settings.shadow_cone == render::ShadowCone::kDeeper) name += "_deeper";
    return name;
}

// One LOD render (and its repetitions) against the exact renders: its directory and row.
void run_lod(const RenderSession& session, const std::string& scene,
             const render::RenderSettings& settings, const ExactRenders& base,
             const std::optional<render::RenderResult>& bias, SweepPlan& plan, ProgressBar& bar,
             Json& rows) {
    const ReferenceOptions& ro = plan.reference;
    const std::string name = run_name(scene, settings, plan);
    const auto lod = render_with_progress(session, settings, bar, name, plan.done++, plan.total);
    std::vector<render::RenderResult> lod_more;
    render::ReferenceInputs reference_in;
    if (base.reference) {
        lod_more =
            render_repetitions(session, settings, ro.seeds, bar, name, plan.done, plan.total);
        reference_in = reference_inputs(*base.reference, settings.mode, *base.exact,
                                        *base.exact_more, lod, lod_more, bias, ro.bias_spp);
    }
    const auto run_dir = plan.runs / name;
    std::filesystem::create_directories(run_dir);
    render::RenderComparison comparison{scene,
                                        session.prepared.scene.triangle_count(),
                                        plan.backend,
                                        settings,
                                        base.noise_seed,
                                        base.exact,
                                        &lod,
                                        base.noise,
                                        0,
                                        view_json(session.prepared.view)};
    if (session.context.area_sampler)
        comparison.area_sampler_bytes = session.context.area_sampler->memory_bytes();
    if (base.reference) comparison.reference = &reference_in;
    if (!session.sensitivity.empty()) comparison.sensitivity = &session.sensitivity;
    const auto stats = render::write_render_report(comparison, run_dir);
    for (const auto& w : stats["warnings"])
        std::fprintf(stderr, "warning (%s): %s\n", name.c_str(), w.get<std::string>().c_str());
    rows.push_back(make_row(stats, "runs/" + name));
    const auto& row = rows.back();
    std::printf("%-32s rel. fetches %.4f  rel. time %.4f  relmse %.3g  flip %s\n", name.c_str(),
                row["relative_fetches"].get<double>(), row["relative_time"].get<double>(),
                row["relmse"].get<double>(), csv_cell(row["flip_mean"]).c_str());
    if (!row["relative_cycles"].is_null()) {
        const std::string band = row["relative_cycles_min"].is_null()
                                     ? std::string()
                                     : " [" + csv_cell(row["relative_cycles_min"]) + ", " +
                                           csv_cell(row["relative_cycles_max"]) + "]";
        std::printf(
            "%-32s rel. cycles %s%s  lod: %s bound, %s waves per slot, total / balanced %s\n", "",
            csv_cell(row["relative_cycles"]).c_str(), band.c_str(),
            csv_cell(row["bound_lod"]).c_str(), csv_cell(row["waves_per_slot_lod"]).c_str(),
            csv_cell(row["total_over_balanced_lod"]).c_str());
    }
    std::fflush(stdout);
}

// One (scene, mode, AO length) group: its reference, then per spp the exact, noise and
// repeated renders, and per angle (and shadow cone) the LOD renders and their rows. The LOD
// bias render (--bias-spp) is made once per angle and cone and shared by every spp.
void run_group(const RenderSession& session, const std::string& scene,
               render::RenderSettings settings, SweepPlan& plan, ProgressBar& bar, Json& rows) {
    const bool ao = settings.mode == render::RenderMode::kAo;
    const ReferenceOptions& ro = plan.reference;
    std::optional<Reference> reference;
    if (ro.enabled())
        reference = obtain_reference(session, render::exact_settings(settings), ro, bar,
                                     scene + " reference", plan.done++, plan.total);
    const std::vector<render::ShadowCone> cones =
        ao ? std::vector<render::ShadowCone>{settings.shadow_cone} : plan.shadow_cones;
    std::map<std::pair<float, render::ShadowCone>, render::RenderResult> bias_of;
    for (const int spp : plan.spps) {
        settings.spp = spp;
        const render::RenderSettings exact_settings = render::exact_settings(settings);
        render::RenderSettings noise_settings = exact_settings;
        noise_settings.seed = render::noise_floor_seed(settings.seed);
        const std::string tag =
            scene + (plan.spp_in_name ? " " + std::to_string(spp) + " spp" : "");
        const auto exact = render_with_progress(session, exact_settings, bar, tag + " exact",
                                                plan.done++, plan.total);
        const auto noise = render_with_progress(session, noise_settings, bar, tag + " noise",
                                                plan.done++, plan.total, false);
        std::vector<render::RenderResult> exact_more;
        if (ro.enabled())
            exact_more = render_repetitions(session, exact_settings, ro.seeds, bar, tag + " exact",
                                            plan.done, plan.total);
        const ExactRenders base{&exact, &noise, &exact_more, noise_settings.seed,
                                reference ? &*reference : nullptr};
        for (const float angle : plan.angles) {
            for (const render::ShadowCone cone : cones) {
                settings.policy.angle_degrees = angle;
                settings.shadow_cone = cone;
                std::optional<render::RenderResult> bias;
                if (ro.enabled() && ro.bias_spp > 0) {
                    const auto key = std::make_pair(angle, cone);
                    if (!bias_of.count(key)) {
                        render::RenderSettings bias_settings = settings;
                        bias_settings.spp = ro.bias_spp;
                        bias_of.emplace(key,
                                        render_untimed(session, bias_settings, bar, tag + " bias",
                                                       plan.done++, plan.total));
                    }
                    bias = bias_of.at(key);
                }
                run_lod(session, scene, settings, base, bias, plan, bar, rows);
            }
        }
    }
}

std::vector<render::ShadowCone> parse_shadow_cones(const OptionParser& options,
                                                   render::ShadowCone cone) {
    if (!options.has("shadow-cones")) return {cone};
    std::vector<render::ShadowCone> out;
    for (const auto& item : split_list(options.get("shadow-cones"), "shadow-cones")) {
        try {
            out.push_back(render::parse_shadow_cone(item));
        } catch (const std::invalid_argument& error) {
            throw UsageError(std::string("--shadow-cones: ") + error.what());
        }
    }
    return out;
}

std::vector<int> parse_spps(const OptionParser& options, int spp) {
    if (!options.has("spps")) return {spp};
    std::vector<int> out;
    for (const auto& item : split_list(options.get("spps"), "spps")) {
        char* end = nullptr;
        const long value = std::strtol(item.c_str(), &end, 10);
        if (end == item.c_str() || *end != '\0' || value < 1 || value > 65536)
            throw UsageError("--spps expects sample counts in 1..65536, got '" + item + "'");
        out.push_back(static_cast<int>(value));
    }
    return out;
}

/// One view request per run of the grid: each of --views, else the one --view / --camera make.
std::vector<ViewRequest> view_requests(const OptionParser& options) {
    const ViewRequest single = view_request_from(options);
    if (!options.has("views")) return {single};
    if (!single.view.empty() || !single.camera.empty())
        throw UsageError("give --views or --view/--camera, not both");
    std::vector<ViewRequest> views;
    for (const auto& name : split_list(options.get("views"), "views")) {
        const bool camera = name.rfind("gltf:", 0) == 0;  // a glTF file's camera
        if (camera) scene::parse_camera_spec(name);
        views.push_back(camera ? ViewRequest{"", name} : ViewRequest{name, ""});
    }
    return views;
}

/// Every (scene, view) pair, scene-major.
std::vector<std::pair<std::string, ViewRequest>> grid_of(const std::vector<std::string>& scenes,
                                                         const std::vector<ViewRequest>& views) {
    std::vector<std::pair<std::string, ViewRequest>> grid;
    for (const auto& scene : scenes)
        for (const auto& view : views) grid.emplace_back(scene, view);
    return grid;
}

}  // namespace

int run_sweep(Args args) {
    OptionParser options("sweep", "--scenes S[,S..] --modes ao,pt --angles T[,T..] --out DIR");
    options
        .value("scenes", "S[,S...]", "built-in scene names or .gltf/.glb paths",
               std::string(scene::kDefaultSceneName))
        .value("views", "V[,V...]",
               "named views (or gltf:N cameras), each a run of the grid (default: --view or "
               "--camera)")
        .value("modes", "M[,M...]", "ao, pt", "ao,pt")
        .value("angles", "T[,T...]", "LOD cone half-angles in degrees (0 = exact)",
               "0,5,10,20,30,45")
        .value("ao-lengths", "L[,L...]", "AO ray lengths in scene units, or auto (0.1 x diagonal)",
               "auto")
        .value("spps", "N[,N...]",
               "samples per pixel of the exact and LOD renders, one set of rows each (the "
               "equal-cost curves; replaces --spp)",
               "")
        .value("shadow-cones", "C[,C...]",
               "path tracing: LOD rows for each shadow-ray cone, exact and/or deeper (replaces "
               "--shadow-cone; the exact renders are shared)",
               "")
        .value("out", "DIR", "output directory: table.csv, table.json, runs/", "out/sweep");
    add_render_options(options);
    add_view_options(options);
    add_reference_options(options);
    if (!options.parse(args)) return 0;

    const render::RenderSettings base = render_settings_from(options);
    const auto scenes = split_list(options.get("scenes"), "scenes");
    const std::vector<ViewRequest> views = view_requests(options);
    const float aspect = static_cast<float>(base.width) / static_cast<float>(base.height);
    std::vector<render::RenderMode> modes;
    for (const auto& m : split_list(options.get("modes"), "modes")) {
        try {
            modes.push_back(render::parse_mode(m));
        } catch (const std::invalid_argument& error) {
            throw UsageError(std::string("--modes: ") + error.what());
        }
    }
    SweepPlan plan;
    plan.angles = parse_number_list(options.get("angles"), "angles");
    for (float angle : plan.angles) {
        try {
            lod::check_policy({angle, base.policy.small_angle_degrees});
        } catch (const std::invalid_argument& error) {
            throw UsageError(std::string("--angles: ") + error.what());
        }
    }
    plan.spps = parse_spps(options, base.spp);
    plan.spp_in_name = options.has("spps");
    plan.shadow_cones = parse_shadow_cones(options, base.shadow_cone);
    plan.reference = reference_options_from(options, base);
    const auto lengths = split_list(options.get("ao-lengths"), "ao-lengths");
    for (const auto& length : lengths) resolve_ao_length(length, 1.0f);
    const long long threads = options.get_int_in("threads", 0, 1024);
    const auto timing_config = timing_from(options);  // a bad config fails before any work
    render::StagedDirectory staging(options.get("out"));
    plan.runs = staging.path() / "runs";
    std::filesystem::create_directories(plan.runs);

    const ReferenceOptions& ro = plan.reference;
    const double repeats = ro.enabled() ? ro.seeds : 1;
    double total = 0;
    for (auto mode : modes) {
        const double lod_runs = static_cast<double>(
            plan.angles.size() * (mode == render::RenderMode::kAo ? 1 : plan.shadow_cones.size()));
        const double per_group =
            (ro.enabled() ? 1.0 : 0.0) +
            static_cast<double>(plan.spps.size()) * (1.0 + repeats + lod_runs * repeats) +
            (ro.bias_spp > 0 ? lod_runs : 0.0);
        total += per_group * (mode == render::RenderMode::kAo ? lengths.size() : 1);
    }
    plan.total = static_cast<double>(scenes.size() * views.size()) * total;
    ProgressBar bar("sweep");
    Json rows = Json::array();
    std::unique_ptr<RenderSession> session;
    std::string session_scene;
    for (const auto& [scene, view] : grid_of(scenes, views)) {
        // A scene is loaded and built once; its views only move the camera.
        if (!session || session_scene != scene) {
            session_scene = scene;
            session = open_render_session(scene, options.get("backend"),
                                          static_cast<unsigned>(threads), base.area_weighted);
            plan.backend = session->backend->name();
            session->timing = timing_config;
            if (session->timing) session->context.timing = &*session->timing;
            if (session->timing && options.flag_set("sensitivity"))
                session->sensitivity = timing::sensitivity_variants(*session->timing);
        }
        session->prepared.view = scene::apply_view(session->prepared.scene, view, aspect);
        plan.view_label = options.has("views") ? "_V" + session->prepared.view.name : "";
        std::replace(plan.view_label.begin(), plan.view_label.end(), ':', '-');
        for (const auto mode : modes) {
            const bool ao = mode == render::RenderMode::kAo;
            const std::vector<std::string> group_lengths =
                ao ? lengths : std::vector<std::string>{"-"};
            for (const auto& length_text : group_lengths) {
                render::RenderSettings settings = base;
                settings.mode = mode;
                if (ao) settings.ao_length = resolve_ao_length(length_text, session->prepared.size);
                run_group(*session, scene, settings, plan, bar, rows);
            }
        }
    }
    const Json meta = {{"backend", plan.backend},
                       {"threads", threads},
                       {"base_settings", render::settings_json(base)}};
    write_tables(staging.path(), meta, rows);
    staging.commit();
    std::printf("table: %s/table.csv, %s/table.json\n", staging.target().c_str(),
                staging.target().c_str());
    return 0;
}

}  // namespace bvhsim::cli
