// bvhsim sweep: a grid of scenes x modes x angles x AO lengths, one row per LOD render, in
// one CSV and one JSON table (DESIGN §10). Each (scene, mode, AO length) renders the exact
// image and the noise floor once; each angle then renders the LOD image with the same random
// numbers. Every run also leaves a render directory (runs/<name>/: images and stats.json,
// as `bvhsim render` writes them) for the report's image sheets.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "bvhsim/cli_args.h"
#include "bvhsim/render_options.h"
#include "bvhsim/render_session.h"
#include "bvhsim/timing_setup.h"
#include "render/output_dir.h"
#include "render/render_report.h"

namespace bvhsim::cli {
namespace {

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

// The stable columns of a row, in table order.
const char* const kColumns[] = {"scene",
                                "mode",
                                "angle",
                                "small_angle",
                                "ao_length",
                                "spp",
                                "width",
                                "height",
                                "rays_exact",
                                "rays_lod",
                                "box_fetches_exact",
                                "tri_fetches_exact",
                                "fetches_exact",
                                "box_fetches_lod",
                                "tri_fetches_lod",
                                "range_fetches_lod",
                                "fetches_lod",
                                "proxies_lod",
                                "relative_fetches",
                                "cycles_exact",
                                "cycles_lod",
                                "relative_cycles",
                                "relative_wave_cycles",
                                "traversal_seconds_exact",
                                "traversal_seconds_lod",
                                "relative_time",
                                "rmse",
                                "relmse",
                                "relmse_eps",
                                "flip_mean",
                                "noise_rmse",
                                "noise_relmse",
                                "noise_flip_mean",
                                "gpu_scale",
                                "waves_per_slot_lod",
                                "total_over_balanced_exact",
                                "total_over_balanced_lod",
                                "bound_lod",
                                "relative_cycles_min",
                                "relative_cycles_max",
                                "run_dir"};

// A key of a render's regime object, or null (no timing).
nlohmann::ordered_json regime_value(const nlohmann::ordered_json& render, const char* key) {
    const auto regime = render.find("regime");
    if (regime == render.end() || !regime->is_object()) return nullptr;
    return regime->value(key, nlohmann::ordered_json());
}

// sensitivity.relative_cycles.<key>, or null without --sensitivity.
nlohmann::ordered_json band_value(const nlohmann::ordered_json& stats, const char* key) {
    const auto band = stats.find("sensitivity");
    if (band == stats.end() || !band->is_object()) return nullptr;
    return band->at("relative_cycles").value(key, nlohmann::ordered_json());
}

nlohmann::ordered_json make_row(const nlohmann::ordered_json& stats, const std::string& run_dir) {
    const auto& s = stats["settings"];
    const auto& e = stats["exact"];
    const auto& l = stats["lod"];
    const bool ao = s["mode"] == "ao";
    return {
        {"scene", stats["scene"]},
        {"mode", s["mode"]},
        {"angle", s["angle_degrees"]},
        {"small_angle", s["small_angle_degrees"]},
        {"ao_length", ao ? s["ao_length"] : nlohmann::ordered_json(nullptr)},
        {"spp", s["spp"]},
        {"width", s["width"]},
        {"height", s["height"]},
        {"rays_exact", e["rays"]},
        {"rays_lod", l["rays"]},
        {"box_fetches_exact", e["box_fetches"]},
        {"tri_fetches_exact", e["tri_fetches"]},
        {"fetches_exact", e["fetches"]},
        {"box_fetches_lod", l["box_fetches"]},
        {"tri_fetches_lod", l["tri_fetches"]},
        {"range_fetches_lod", l["range_fetches"]},
        {"fetches_lod", l["fetches"]},
        {"proxies_lod", l["proxies"]},
        {"relative_fetches", stats["relative"]["fetches"]},
        {"cycles_exact", e.value("cycles", nlohmann::ordered_json())},
        {"cycles_lod", l.value("cycles", nlohmann::ordered_json())},
        {"relative_cycles", stats["relative"].value("cycles", nlohmann::ordered_json())},
        {"relative_wave_cycles", stats["relative"].value("wave_cycles", nlohmann::ordered_json())},
        {"traversal_seconds_exact", e["traversal_seconds"]},
        {"traversal_seconds_lod", l["traversal_seconds"]},
        {"relative_time", stats["relative"]["traversal_seconds"]},
        {"rmse", stats["error"]["rmse"]},
        {"relmse", stats["error"]["relmse"]},
        {"relmse_eps", stats["error"]["relmse_eps"]},
        {"flip_mean", stats["error"]["flip_mean"]},
        {"noise_rmse", stats["noise_floor"]["rmse"]},
        {"noise_relmse", stats["noise_floor"]["relmse"]},
        {"noise_flip_mean", stats["noise_floor"]["flip_mean"]},
        {"gpu_scale", stats.contains("timing") && stats["timing"].is_object()
                          ? stats["timing"]["gpu_scale"]
                          : nlohmann::ordered_json(nullptr)},
        {"waves_per_slot_lod", regime_value(l, "waves_per_slot")},
        {"total_over_balanced_exact", regime_value(e, "total_over_balanced")},
        {"total_over_balanced_lod", regime_value(l, "total_over_balanced")},
        {"bound_lod", regime_value(l, "bound")},
        {"relative_cycles_min", band_value(stats, "min")},
        {"relative_cycles_max", band_value(stats, "max")},
        {"run_dir", run_dir}};
}

std::string csv_cell(const nlohmann::ordered_json& value) {
    if (value.is_null()) return "";
    if (value.is_string()) return value.get<std::string>();
    return value.dump();
}

void write_tables(const std::filesystem::path& dir, const nlohmann::ordered_json& meta,
                  const nlohmann::ordered_json& rows) {
    nlohmann::ordered_json table = meta;
    table["columns"] = kColumns;
    table["rows"] = rows;
    std::ofstream(dir / "table.json") << table.dump(2) << '\n';
    std::ofstream csv(dir / "table.csv");
    for (size_t i = 0; i < std::size(kColumns); ++i) csv << (i ? "," : "") << kColumns[i];
    csv << '\n';
    for (const auto& row : rows) {
        for (size_t i = 0; i < std::size(kColumns); ++i)
            csv << (i ? "," : "") << csv_cell(row[kColumns[i]]);
        csv << '\n';
    }
}

}  // namespace

int run_sweep(Args args) {
    OptionParser options("sweep", "--scenes S[,S..] --modes ao,pt --angles T[,T..] --out DIR");
    options.value("scenes", "S[,S...]", "built-in scene names or .gltf/.glb paths", "loft")
        .value("modes", "M[,M...]", "ao, pt", "ao,pt")
        .value("angles", "T[,T...]", "LOD cone half-angles in degrees (0 = exact)",
               "0,5,10,20,30,45")
        .value("ao-lengths", "L[,L...]", "AO ray lengths in scene units, or auto (0.1 x diagonal)",
               "auto")
        .value("out", "DIR", "output directory: table.csv, table.json, runs/", "out/sweep");
    add_render_options(options);
    if (!options.parse(args)) return 0;

    const render::RenderSettings base = render_settings_from(options);
    const auto scenes = split_list(options.get("scenes"), "scenes");
    std::vector<render::RenderMode> modes;
    for (const auto& m : split_list(options.get("modes"), "modes")) {
        try {
            modes.push_back(render::parse_mode(m));
        } catch (const std::invalid_argument& error) {
            throw UsageError(std::string("--modes: ") + error.what());
        }
    }
    const auto angles = parse_number_list(options.get("angles"), "angles");
    for (float angle : angles) {
        try {
            lod::check_policy({angle, base.policy.small_angle_degrees});
        } catch (const std::invalid_argument& error) {
            throw UsageError(std::string("--angles: ") + error.what());
        }
    }
    const auto lengths = split_list(options.get("ao-lengths"), "ao-lengths");
    for (const auto& length : lengths) resolve_ao_length(length, 1.0f);
    const long long threads = options.get_int("threads");
    if (threads < 0 || threads > 1024) throw UsageError("--threads must be in 0..1024");
    const auto timing_config = timing_from(options);  // a bad config fails before any work
    render::StagedDirectory staging(options.get("out"));
    std::filesystem::create_directories(staging.path() / "runs");

    size_t groups = 0;
    for (auto mode : modes) groups += mode == render::RenderMode::ao ? lengths.size() : 1;
    const double total = static_cast<double>(scenes.size() * groups * (angles.size() + 2));
    double done = 0;
    ProgressBar bar("sweep");
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    std::string backend_name;
    for (const auto& scene : scenes) {
        const auto session = open_render_session(
            scene, options.get("backend"), static_cast<unsigned>(threads), base.area_weighted);
        backend_name = session->backend->name();
        session->timing = timing_config;
        if (session->timing) session->context.timing = &*session->timing;
        if (session->timing && options.flag_set("sensitivity"))
            session->sensitivity = timing::sensitivity_variants(*session->timing);
        auto band = [&](bool on) {
            session->context.sensitivity =
                on && !session->sensitivity.empty() ? &session->sensitivity : nullptr;
        };
        for (const auto mode : modes) {
            const bool ao = mode == render::RenderMode::ao;
            const std::vector<std::string> group_lengths =
                ao ? lengths : std::vector<std::string>{"-"};
            for (const auto& length_text : group_lengths) {
                render::RenderSettings settings = base;
                settings.mode = mode;
                if (ao) settings.ao_length = resolve_ao_length(length_text, session->prepared.size);
                const render::RenderSettings exact_settings = render::exact_settings(settings);
                render::RenderSettings noise_settings = exact_settings;
                noise_settings.seed = render::noise_floor_seed(settings.seed);
                band(true);
                const auto exact = render_with_progress(*session, exact_settings, bar,
                                                        scene + " exact", done++, total);
                band(false);  // the noise floor's cycles are not compared
                const auto noise = render_with_progress(*session, noise_settings, bar,
                                                        scene + " noise", done++, total);
                band(true);
                for (const float angle : angles) {
                    settings.policy.angle_degrees = angle;
                    const auto lod =
                        render_with_progress(*session, settings, bar,
                                             scene + " T=" + number_label(angle), done++, total);
                    std::string name = std::filesystem::path(scene).stem().string() + "_" +
                                       render::mode_name(mode);
                    if (ao) name += "_L" + number_label(settings.ao_length);
                    name += "_T" + number_label(angle);
                    const auto run_dir = staging.path() / "runs" / name;
                    std::filesystem::create_directories(run_dir);
                    render::RenderComparison comparison{scene,
                                                        session->prepared.scene.triangle_count(),
                                                        backend_name,
                                                        settings,
                                                        noise_settings.seed,
                                                        &exact,
                                                        &lod,
                                                        &noise,
                                                        0};
                    if (!session->sensitivity.empty())
                        comparison.sensitivity = &session->sensitivity;
                    if (session->context.area_sampler)
                        comparison.area_sampler_bytes =
                            session->context.area_sampler->memory_bytes();
                    const auto stats = render::write_render_report(comparison, run_dir);
                    for (const auto& w : stats["warnings"])
                        std::fprintf(stderr, "warning (%s): %s\n", name.c_str(),
                                     w.get<std::string>().c_str());
                    rows.push_back(make_row(stats, "runs/" + name));
                    const auto& row = rows.back();
                    std::printf("%-28s rel. fetches %.4f  rel. time %.4f  relmse %.3g  flip %s\n",
                                name.c_str(), row["relative_fetches"].get<double>(),
                                row["relative_time"].get<double>(), row["relmse"].get<double>(),
                                csv_cell(row["flip_mean"]).c_str());
                    if (!row["relative_cycles"].is_null())
                        std::printf(
                            "%-28s rel. cycles %s [%s, %s]  lod: %s bound, %s waves per "
                            "slot, total / balanced %s\n",
                            "", csv_cell(row["relative_cycles"]).c_str(),
                            csv_cell(row["relative_cycles_min"]).c_str(),
                            csv_cell(row["relative_cycles_max"]).c_str(),
                            csv_cell(row["bound_lod"]).c_str(),
                            csv_cell(row["waves_per_slot_lod"]).c_str(),
                            csv_cell(row["total_over_balanced_lod"]).c_str());
                    std::fflush(stdout);
                }
            }
        }
    }
    const nlohmann::ordered_json meta = {{"backend", backend_name},
                                         {"threads", threads},
                                         {"base_settings", render::settings_json(base)}};
    write_tables(staging.path(), meta, rows);
    staging.commit();
    std::printf("table: %s/table.csv, %s/table.json\n", staging.target().c_str(),
                staging.target().c_str());
    return 0;
}

}  // namespace bvhsim::cli
