#include "sweep_options.h"

#include <algorithm>

#include "bvh_format_options.h"
#include "bvhsim/render/render_report.h"
#include "bvhsim/scene/builtin_scenes.h"
#include "reference_options.h"
#include "render_options.h"
#include "scene_setup.h"
#include "timing_setup.h"
#include "view_options.h"

namespace bvhsim::cli {
namespace {

// Each item of the list option `name` through `parse`; an item it rejects (std::invalid_argument)
// is a UsageError naming the option.
template <typename Parse>
auto parse_each(const OptionParser& options, const std::string& name, Parse parse) {
    std::vector<decltype(parse(std::string()))> out;
    for (const auto& item : options.get_list(name)) {
        try {
            out.push_back(parse(item));
        } catch (const std::invalid_argument& error) {
            throw UsageError("--" + name + ": " + error.what());
        }
    }
    return out;
}

std::vector<render::ShadowCone> parse_shadow_cones(const OptionParser& options,
                                                   render::ShadowCone cone) {
    if (!options.has("shadow-cones")) return {cone};
    return parse_each(options, "shadow-cones",
                      [](const std::string& item) { return render::parse_shadow_cone(item); });
}

std::vector<int> parse_spps(const OptionParser& options, int spp) {
    if (!options.has("spps")) return {spp};
    std::vector<int> out;
    for (const auto& item : options.get_list("spps")) {
        char* end = nullptr;
        const long value = std::strtol(item.c_str(), &end, 10);
        if (end == item.c_str() || *end != '\0' || value < 1 || value > 65536)
            throw UsageError("--spps expects sample counts in 1..65536, got '" + item + "'");
        out.push_back(static_cast<int>(value));
    }
    return out;
}

std::vector<render::RenderMode> parse_modes(const OptionParser& options) {
    return parse_each(options, "modes",
                      [](const std::string& item) { return render::parse_mode(item); });
}

/// One view request per run of the grid: each of --views, else the one --view / --camera make.
std::vector<ViewRequest> view_requests(const OptionParser& options) {
    const ViewRequest single = view_request_from(options);
    if (!options.has("views")) return {single};
    if (!single.view.empty() || !single.camera.empty())
        throw UsageError("give --views or --view/--camera, not both");
    std::vector<ViewRequest> views;
    for (const auto& name : options.get_list("views")) {
        const bool camera = name.rfind("gltf:", 0) == 0;  // a glTF file's camera
        if (camera) scene::parse_camera_spec(name);
        views.push_back(camera ? ViewRequest{"", name} : ViewRequest{name, ""});
    }
    return views;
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
        .value("policies", "P[,P...]",
               "LOD acceptance policies, each a set of LOD rows: paper, dither[:spread=S], "
               "distance[:at=entry|exit], coverage[:miss=pass|descend] (docs/lod_policies.md; "
               "replaces --lod-policy)",
               "")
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
    add_lod_policy_option(options);
    add_view_options(options);
    add_bvh_format_options(options);
    options.value("bvh-formats", "F[,F...]",
                  "node formats, each a run of the grid: radv, amdvlk or a format name such as "
                  "box16=leaf,pairs=on (default: --bvh-format and its finer options)");
    add_reference_options(options);
}

// One node format per run of the grid: each of --bvh-formats, else the one the single-format
// options make.
std::vector<bvh::NodeFormat> bvh_formats(const OptionParser& options) {
    const bvh::NodeFormat single = bvh_format_from(options);
    if (!options.has("bvh-formats")) return {single};
    for (const char* name :
         {"bvh-format", "box16", "box16-threshold", "triangle-pairs", "collapse"})
        if (options.has(name))
            throw UsageError(std::string("give --bvh-formats or --") + name + ", not both");
    std::vector<bvh::NodeFormat> formats;
    for (const auto& name : options.get_list("bvh-formats")) {
        const bvh::NodeFormat format = parse_bvh_format(name, "--bvh-formats");
        if (std::find(formats.begin(), formats.end(), format) != formats.end())
            throw UsageError("--bvh-formats names " + name + " twice");
        formats.push_back(format);
    }
    return formats;
}

void add_sweep_options(OptionParser& options) {
    add_sweep_grid_options(options);
    options
        .value("out", "DIR", "output directory: table.csv, table.json, runs/, cells/", "out/sweep")
        .flag("list-cells",
              "print the grid's cells as JSON lines (key, settings, run_dir, batch, ...) and exit")
        .value("cell", "KEY[,KEY...]",
               "run only these cells (keys from --list-cells): runs/<name>/ and "
               "cells/<KEY>/row.json under --out, whose other contents stay")
        .flag("assemble", "write table.csv and table.json under --out from the cells' records");
    add_sweep_cell_options(options);
}

std::span<const SweepSetting> sweep_settings() {
    using enum CellKeyEffect;
    static const SweepSetting table[] = {
        // The grid's lists.
        {"scenes", "cornell,torus", kGridShape},
        {"views", "front,corner", kGridShape},
        {"modes", "pt", kGridShape},
        {"angles", "0,20", kGridShape},
        {"ao-lengths", "0.5", kAmbientOcclusion},
        {"spps", "1,2", kGridShape},
        {"policies", "paper,dither", kGridShape},
        {"lod-policy", "dither", kEveryCell},
        {"shadow-cones", "deeper", kPathTracing},
        // The steps and where they write: no result.
        {"out", "{dir}/elsewhere", kNone},
        {"list-cells", "", kNone},
        {"cell", "0123456789abcdef0123456789abcdef", kNone},
        {"assemble", "", kNone},
        // The render settings of every cell (settings_json).
        {"spp", "2", kEveryCell},
        {"size", "16x10", kEveryCell},
        {"seed", "3", kEveryCell},
        {"ao-rays", "3", kAmbientOcclusion},
        // stats.json names the backend, and the traversal times are the backend's.
        {"backend", "opencl", kEveryCell},
        {"threads", "1", kNone},
        {"small-angle", "5", kEveryCell},  // the small_angle column of every row
        {"max-bounces", "3", kPathTracing},
        {"rr-start", "1", kPathTracing},
        {"specular-roughness", "0.5", kPathTracing},
        {"shadow-cone", "deeper", kPathTracing},
        {"environment", "uniform:0.5,0.5,0.5", kPathTracing},
        {"area-weighted", "", kEveryCell},  // also the AO rows' sampler bytes
        // The timing model.
        {"timing-config", "{dir}/timing.json", kEveryCell},
        {"gpu-scale", "0.5", kEveryCell},
        {"timing-density", "run", kEveryCell},
        {"no-timing", "", kEveryCell},
        {"sensitivity", "", kEveryCell},
        // The view of every cell.
        {"view", "corner", kEveryCell},
        {"camera", "0,1,3,0,1,0,40", kEveryCell},
        // The reference and what is measured against it.
        {"reference-spp", "4", kEveryCell},
        {"reference-seed", "77", kEveryCell, "--reference-spp 4"},
        {"bias-spp", "2", kEveryCell, "--reference-spp 4"},
        {"seeds", "2", kEveryCell, "--reference-spp 4"},
        {"cache-dir", "{dir}/cache", kNone, "--reference-spp 4"},
        // The node formats of every cell's BVH (docs/bvh_formats.md); --bvh-formats adds runs.
        {"bvh-format", "amdvlk", kEveryCell},
        {"box16", "all", kEveryCell},
        {"box16-threshold", "1.5", kEveryCell},
        {"triangle-pairs", "on", kEveryCell},
        {"collapse", "dense", kEveryCell},
        {"bvh-formats", "radv,amdvlk", kGridShape},
    };
    return table;
}

SweepGrid sweep_grid_from(const OptionParser& options) {
    SweepGrid grid;
    grid.base = render_settings_from(options);
    grid.scenes = options.get_list("scenes");
    grid.views = view_requests(options);
    grid.views_given = options.has("views");
    grid.formats = bvh_formats(options);
    grid.formats_given = options.has("bvh-formats");
    grid.modes = parse_modes(options);
    grid.angles = parse_number_list(options.get("angles"), "angles");
    for (float angle : grid.angles) {
        try {
            traversal::check_policy({angle, grid.base.policy.small_angle_degrees, {}});
        } catch (const std::invalid_argument& error) {
            throw UsageError(std::string("--angles: ") + error.what());
        }
    }
    grid.base.policy.accept = lod_policy_from(options);
    grid.policies = {grid.base.policy.accept};
    if (options.has("policies")) {
        if (options.has("lod-policy"))
            throw UsageError("give --policies or --lod-policy, not both");
        try {
            grid.policies = traversal::parse_accept_policies(options.get("policies"));
        } catch (const std::invalid_argument& error) {
            throw UsageError(std::string("--policies: ") + error.what());
        }
    }
    grid.spps = parse_spps(options, grid.base.spp);
    grid.spps_given = options.has("spps");
    grid.shadow_cones = parse_shadow_cones(options, grid.base.shadow_cone);
    grid.reference = reference_options_from(options, grid.base);
    grid.ao_lengths = options.get_list("ao-lengths");
    for (const auto& length : grid.ao_lengths) resolve_ao_length(length, 1.0f);
    const RayOptions rays = ray_options_from(options);
    grid.threads = rays.threads;
    grid.backend = rays.backend;
    grid.timing = timing_from(options);  // a bad config fails before any work
    grid.sensitivity = options.flag_set("sensitivity");
    grid.density = timing_density_from(options);
    return grid;
}

}  // namespace bvhsim::cli
