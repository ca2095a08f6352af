#include "bvhsim/study/sweep_grid.h"

#include <algorithm>
#include <cstdio>

#include "bvhsim/render/reference_cache.h"
#include "bvhsim/render/render_report.h"
#include "bvhsim/scene/builtin_scenes.h"
#include "bvhsim/scene/fingerprint.h"
#include "bvhsim/scene/scene_source.h"

namespace bvhsim::study {
namespace {

using Json = nlohmann::ordered_json;

std::string number_label(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

// A scene with one view applied, or why it could not be loaded.
struct LoadedView {
    std::string error;
    std::string fingerprint;  // of the scene, its camera included
    scene::View view;
    Json camera;
    float size = 1.0f;  // the bounds' diagonal (AO length "auto")
    bool lit = true;    // the scene has a light of its own (environment "auto")
};

Json camera_json(const scene::Camera& camera) {
    auto vec = [](glm::vec3 v) { return Json::array({v.x, v.y, v.z}); };
    return {{"position", vec(camera.position)},
            {"look_direction", vec(camera.look_direction)},
            {"up", vec(camera.up)},
            {"vertical_fov_degrees", camera.vertical_fov_degrees},
            {"aspect", camera.aspect}};
}

LoadedView load_view(scene::Scene& scene, const scene::ViewRequest& request, float aspect) {
    LoadedView out;
    out.view = scene::apply_view(scene, request, aspect);
    out.fingerprint = scene::fingerprint_hex(scene::scene_fingerprint(scene));
    out.camera = camera_json(scene.camera);
    out.size = glm::length(scene::scene_bounds(scene).extent());
    out.lit = scene::has_light(scene);
    return out;
}

std::string run_name(const SweepGrid& grid, const SweepCell& cell) {
    const render::RenderSettings& s = cell.settings;
    const bool ao = s.mode == render::RenderMode::kAo;
    std::string view_label = grid.views_given ? "_V" + cell.view_name : "";
    std::replace(view_label.begin(), view_label.end(), ':', '-');
    std::string format_label = grid.formats_given ? "_F" + bvh::format_name(cell.format) : "";
    for (char& c : format_label)
        if (c == ':' || c == ',' || c == '=') c = '-';
    std::string name = std::filesystem::path(cell.scene).stem().string() + view_label +
                       format_label + "_" + render::mode_name(s.mode);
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
        id["view"] = render::view_json(loaded.view);
        id["camera"] = loaded.camera;
    } else {
        id["scene_error"] = loaded.error;
        id["view"] = {{"view", cell.view.view}, {"camera", cell.view.camera}};
        id["ao_length_text"] = length_text;
    }
    // Only another format joins the key: RADV cells keep the keys they had before formats.
    if (cell.format != bvh::radv_format()) id["bvh_format"] = bvh::format_name(cell.format);
    id["name"] = cell.name;
    id["settings"] = render::settings_json(cell.settings);
    id["area_weighted"] = grid.base.area_weighted;  // also the AO stats' sampler bytes
    id["noise_seed"] = render::noise_floor_seed(cell.settings.seed);
    const render::ReferenceOptions& ro = grid.reference;
    id["reference"] = ro.enabled() ? Json{{"spp", ro.spp},
                                          {"seed", ro.seed},
                                          {"bias_spp", ro.bias_spp},
                                          {"seeds", ro.seeds}}
                                   : Json(nullptr);
    id["backend"] = grid.backend;
    id["timing"] = grid.timing ? Json::parse(grid.timing->to_json().dump()) : Json(nullptr);
    id["sensitivity"] = grid.sensitivity;
    // Cells timed before the density rule timed their own rays: their keys stay those of
    // --timing-density run.
    if (grid.timing && grid.density == traversal::TimingDensity::kFrame)
        id["timing_density"] = traversal::timing_density_name(grid.density);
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
void add_view_cells(const SweepGrid& grid, const std::string& scene, const scene::ViewRequest& view,
                    const LoadedView& loaded, const bvh::NodeFormat& format,
                    std::vector<SweepCell>& cells) {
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
                        cell.format = format;
                        cell.view_name = loaded.error.empty() ? loaded.view.name : view.view;
                        cell.error = loaded.error;
                        cell.settings = grid.base;
                        cell.settings.mode = mode;
                        if (ao)
                            cell.settings.ao_length =
                                render::resolve_ao_length(length, loaded.size);
                        cell.settings.spp = spp;
                        cell.settings.policy.angle_degrees = angle;
                        cell.settings.shadow_cone = cone;
                        cell.settings.environment =
                            render::resolve_environment(grid.base.environment, loaded.lit);
                        cell.name = run_name(grid, cell);
                        identify(grid, cell, loaded, ao ? length : "");
                        cells.push_back(std::move(cell));
                    }
                }
            }
        }
    }
}

// One warning per scene that path tracing lights with the default sky.
void warn_if_unlit(const SweepGrid& grid, const std::string& name,
                   const std::optional<scene::Scene>& scene) {
    const bool pt = std::find(grid.modes.begin(), grid.modes.end(), render::RenderMode::kPt) !=
                    grid.modes.end();
    if (!pt || !scene || scene::has_light(*scene)) return;
    if (!render::resolve_environment(grid.base.environment, false).default_sky) return;
    std::fprintf(stderr, "bvhsim sweep: warning: %s\n", render::default_sky_warning(name).c_str());
}

}  // namespace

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
            for (const auto& format : grid.formats)
                add_view_cells(grid, name, view, loaded, format, cells);
        }
        warn_if_unlit(grid, name, scene);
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
        {"bvh_format", bvh::format_name(cell.format)},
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

}  // namespace bvhsim::study
