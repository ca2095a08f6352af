#include "bvhsim/sweep_grid.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "bvhsim/render/reference_cache.h"
#include "bvhsim/render/render_report.h"
#include "bvhsim/render_options.h"
#include "bvhsim/scene/builtin_scenes.h"
#include "bvhsim/scene/fingerprint.h"
#include "bvhsim/scene/scene_source.h"
#include "bvhsim/scene_setup.h"
#include "bvhsim/timing_setup.h"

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

std::vector<render::RenderMode> parse_modes(const OptionParser& options) {
    std::vector<render::RenderMode> modes;
    for (const auto& m : split_list(options.get("modes"), "modes")) {
        try {
            modes.push_back(render::parse_mode(m));
        } catch (const std::invalid_argument& error) {
            throw UsageError(std::string("--modes: ") + error.what());
        }
    }
    return modes;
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

// A scene with one view applied, or why it could not be loaded.
struct LoadedView {
    std::string error;
    std::string fingerprint;  // of the scene, its camera included
    scene::View view;
    Json camera;
    float size = 1.0f;  // the bounds' diagonal (AO length "auto")
};

Json camera_json(const scene::Camera& camera) {
    auto vec = [](glm::vec3 v) { return Json::array({v.x, v.y, v.z}); };
    return {{"position", vec(camera.position)},
            {"look_direction", vec(camera.look_direction)},
            {"up", vec(camera.up)},
            {"vertical_fov_degrees", camera.vertical_fov_degrees},
            {"aspect", camera.aspect}};
}

LoadedView load_view(scene::Scene& scene, const ViewRequest& request, float aspect) {
    LoadedView out;
    out.view = scene::apply_view(scene, request, aspect);
    out.fingerprint = scene::fingerprint_hex(scene::scene_fingerprint(scene));
    out.camera = camera_json(scene.camera);
    out.size = glm::length(scene::scene_bounds(scene).extent());
    return out;
}

std::string run_name(const SweepGrid& grid, const SweepCell& cell) {
    const render::RenderSettings& s = cell.settings;
    const bool ao = s.mode == render::RenderMode::kAo;
    std::string view_label = grid.views_given ? "_V" + cell.view_name : "";
    std::replace(view_label.begin(), view_label.end(), ':', '-');
    std::string name = std::filesystem::path(cell.scene).stem().string() + view_label + "_" +
                       render::mode_name(s.mode);
    if (ao) name += "_L" + number_label(s.ao_length);
    if (grid.spps_given) name += "_S" + std::to_string(s.spp);
    name += "_T" + number_label(s.policy.angle_degrees);
    if (!ao && s.shadow_cone == render::ShadowCone::kDeeper) name += "_deeper";
    return name;
}

// Everything that changes a cell's outputs (its run directory and its row), in a fixed order.
Json identity(const SweepGrid& grid, const SweepCell& cell, const LoadedView& loaded,
              const std::string& length_text) {
    Json id = {{"format", kSweepCellFormat}, {"scene", cell.scene}};
    if (loaded.error.empty()) {
        id["scene_fingerprint"] = loaded.fingerprint;
        id["view"] = view_json(loaded.view);
        id["camera"] = loaded.camera;
    } else {
        id["scene_error"] = loaded.error;
        id["view"] = {{"view", cell.view.view}, {"camera", cell.view.camera}};
        id["ao_length_text"] = length_text;
    }
    id["name"] = cell.name;
    id["settings"] = render::settings_json(cell.settings);
    id["area_weighted"] = grid.base.area_weighted;  // also the AO stats' sampler bytes
    id["noise_seed"] = render::noise_floor_seed(cell.settings.seed);
    const ReferenceOptions& ro = grid.reference;
    id["reference"] = ro.enabled() ? Json{{"spp", ro.spp},
                                          {"seed", ro.seed},
                                          {"bias_spp", ro.bias_spp},
                                          {"seeds", ro.seeds}}
                                   : Json(nullptr);
    id["backend"] = grid.backend;
    id["timing"] = grid.timing ? Json::parse(grid.timing->to_json().dump()) : Json(nullptr);
    id["sensitivity"] = grid.sensitivity;
    return id;
}

std::string hashed(const std::string& kind, const Json& identity) {
    return render::reference_key(kind + "\n" + identity.dump());
}

// Key, batch, group and shared ids of a cell whose name and settings are set.
void identify(const SweepGrid& grid, SweepCell& cell, const LoadedView& loaded,
              const std::string& length_text) {
    Json id = identity(grid, cell, loaded, length_text);
    cell.key = hashed("cell", id);
    // The exact renders do not depend on T or the shadow cone, the reference also not on spp.
    id["name"] = "";
    id["settings"]["angle_degrees"] = 0.0;
    if (id["settings"].contains("shadow_cone")) id["settings"]["shadow_cone"] = "exact";
    cell.batch = hashed("batch", id);
    id["settings"]["spp"] = 0;
    cell.group = hashed("group", id);
    if (grid.reference.enabled()) cell.reference_id = hashed("reference", id);
    if (grid.reference.enabled() && grid.reference.bias_spp > 0) {
        Json bias = identity(grid, cell, loaded, length_text);
        bias["name"] = "";
        bias["settings"]["spp"] = 0;
        cell.bias_id = hashed("lod_bias", bias);
    }
}

// The cells of one (scene, view), in table order.
void add_view_cells(const SweepGrid& grid, const std::string& scene, const ViewRequest& view,
                    const LoadedView& loaded, std::vector<SweepCell>& cells) {
    for (const auto mode : grid.modes) {
        const bool ao = mode == render::RenderMode::kAo;
        const auto lengths = ao ? grid.ao_lengths : std::vector<std::string>{"-"};
        const auto cones =
            ao ? std::vector<render::ShadowCone>{grid.base.shadow_cone} : grid.shadow_cones;
        for (const auto& length : lengths) {
            for (const int spp : grid.spps) {
                for (const float angle : grid.angles) {
                    for (const auto cone : cones) {
                        SweepCell cell;
                        cell.index = cells.size();
                        cell.scene = scene;
                        cell.view = view;
                        cell.view_name = loaded.error.empty() ? loaded.view.name : view.view;
                        cell.error = loaded.error;
                        cell.settings = grid.base;
                        cell.settings.mode = mode;
                        if (ao) cell.settings.ao_length = resolve_ao_length(length, loaded.size);
                        cell.settings.spp = spp;
                        cell.settings.policy.angle_degrees = angle;
                        cell.settings.shadow_cone = cone;
                        cell.name = run_name(grid, cell);
                        identify(grid, cell, loaded, ao ? length : "");
                        cells.push_back(std::move(cell));
                    }
                }
            }
        }
    }
}

}  // namespace

void add_sweep_grid_options(OptionParser& options) {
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
               "");
}

void add_sweep_cell_options(OptionParser& options) {
    add_render_options(options);
    add_view_options(options);
    add_reference_options(options);
}

SweepGrid sweep_grid_from(const OptionParser& options) {
    SweepGrid grid;
    grid.base = render_settings_from(options);
    grid.scenes = split_list(options.get("scenes"), "scenes");
    grid.views = view_requests(options);
    grid.views_given = options.has("views");
    grid.modes = parse_modes(options);
    grid.angles = parse_number_list(options.get("angles"), "angles");
    for (float angle : grid.angles) {
        try {
            lod::check_policy({angle, grid.base.policy.small_angle_degrees});
        } catch (const std::invalid_argument& error) {
            throw UsageError(std::string("--angles: ") + error.what());
        }
    }
    grid.spps = parse_spps(options, grid.base.spp);
    grid.spps_given = options.has("spps");
    grid.shadow_cones = parse_shadow_cones(options, grid.base.shadow_cone);
    grid.reference = reference_options_from(options, grid.base);
    grid.ao_lengths = split_list(options.get("ao-lengths"), "ao-lengths");
    for (const auto& length : grid.ao_lengths) resolve_ao_length(length, 1.0f);
    grid.threads = options.get_int_in("threads", 0, 1024);
    grid.backend = options.get("backend");
    grid.timing = timing_from(options);  // a bad config fails before any work
    grid.sensitivity = options.flag_set("sensitivity");
    return grid;
}

std::vector<SweepCell> grid_cells(const SweepGrid& grid, bool strict) {
    const float aspect = static_cast<float>(grid.base.width) / static_cast<float>(grid.base.height);
    std::vector<SweepCell> cells;
    for (const auto& name : grid.scenes) {
        std::optional<scene::Scene> scene;
        std::string scene_error;
        try {
            scene = scene::load_scene(name);
        } catch (const std::exception& error) {
            if (strict) throw;
            scene_error = error.what();
        }
        for (const auto& view : grid.views) {
            LoadedView loaded;
            loaded.error = scene_error;
            if (scene) {
                try {
                    loaded = load_view(*scene, view, aspect);
                } catch (const std::exception& error) {
                    if (strict) throw;
                    loaded.error = error.what();
                }
            }
            add_view_cells(grid, name, view, loaded, cells);
        }
    }
    return cells;
}

nlohmann::ordered_json cell_json(const SweepCell& cell) {
    const render::RenderSettings& s = cell.settings;
    const bool ao = s.mode == render::RenderMode::kAo;
    Json line = {
        {"key", cell.key},
        {"index", cell.index},
        {"scene", cell.scene},
        {"view", cell.view_name},
        {"mode", render::mode_name(s.mode)},
        {"ao_length", ao && cell.error.empty() ? Json(s.ao_length) : Json(nullptr)},
        {"spp", s.spp},
        {"angle", s.policy.angle_degrees},
        {"shadow_cone", ao ? Json(nullptr) : Json(render::shadow_cone_name(s.shadow_cone))},
        {"run_dir", "runs/" + cell.name},
        {"batch", cell.batch},
        {"group", cell.group},
        {"shared", Json::array()},
        {"settings", render::settings_json(s)}};
    for (const auto* id : {&cell.reference_id, &cell.bias_id})
        if (!id->empty()) line["shared"].push_back(*id);
    if (!cell.error.empty()) line["error"] = cell.error;
    return line;
}

}  // namespace bvhsim::cli
