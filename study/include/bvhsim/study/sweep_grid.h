// sweep_grid.h: the grid of a study (`bvhsim sweep`) as cells (docs/cli.md §4). A cell is one row
// of the table: one (scene, view, mode, AO length, spp, angle, shadow cone). Each has a content key
// over everything that changes its result, so a cell can be listed (--list-cells), run alone
// (--cell KEY) and kept in a result cache; the single-process sweep runs the same cells.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bvhsim/bvh/node_format.h"
#include "bvhsim/render/reference_render.h"
#include "bvhsim/render/render_settings.h"
#include "bvhsim/scene/view_request.h"
#include "bvhsim/timing/timing_config.h"
#include "bvhsim/traversal/density_tiles.h"

namespace bvhsim::study {

/// Bumped whenever a cell's outputs change for the same key (new row columns, another model):
/// results cached under an older key are then never reused.
inline constexpr int kSweepCellFormat = 2;  // 2: rows gain the memory columns

/// The grid the options describe: what every cell shares and the lists it spans.
struct SweepGrid {
    render::RenderSettings base;
    std::vector<std::string> scenes;
    std::vector<scene::ViewRequest> views;
    bool views_given = false;  ///< --views: run names carry _V<view>
    std::vector<bvh::NodeFormat> formats = {bvh::radv_format()};
    bool formats_given = false;  ///< --bvh-formats: run names carry _F<format>
    std::vector<render::RenderMode> modes;
    std::vector<std::string> ao_lengths;  ///< as given ("auto" resolves per scene)
    std::vector<int> spps;
    bool spps_given = false;  ///< --spps: run names carry _S<spp>
    std::vector<float> angles;
    std::vector<traversal::AcceptPolicy> policies = {traversal::AcceptPolicy{}};  ///< --policies
    std::vector<render::ShadowCone> shadow_cones;  ///< of the path-tracing LOD renders
    render::ReferenceOptions reference;
    std::string backend;
    long long threads = 0;
    std::optional<timing::TimingConfig> timing;
    bool sensitivity = false;
    /// The rays the timing model times (--timing-density; isa_model/timing/README.md).
    traversal::TimingDensity density = traversal::TimingDensity::kFrame;
};

/// One row of the grid.
struct SweepCell {
    size_t index = 0;  ///< position in the grid, the row's place in the table
    std::string scene;
    scene::ViewRequest view;
    std::string view_name;            ///< the view in effect (empty when `error` is set)
    bvh::NodeFormat format;           ///< the node formats of its BVH
    render::RenderSettings settings;  ///< of its LOD render (mode, AO length, spp, T, cone)
    std::string name;                 ///< its run directory: runs/<name>
    std::string key;                  ///< content key, 32 hex digits
    /// Cells with equal `batch` share their exact, noise-floor and repeated exact renders
    /// (same scene, view, mode, AO length and spp); cells with equal `group` share the
    /// reference (same scene, view, mode and AO length).
    std::string batch, group;
    /// Ids of the cached renders the cell reads, empty when it has none: its reference and
    /// its LOD bias render (--bias-spp). The cell's record maps each id to its cache key.
    std::string reference_id, bias_id;
    std::string error;  ///< set: the scene or view could not be loaded here
};

/// Every cell of the grid in table order (scene, view, format, mode, AO length, spp, angle,
/// cone).
/// Scenes are loaded, not built. `strict`: a scene or view that fails throws; otherwise its
/// cells carry the error (and a key that records it) so the rest of the grid stays usable.
std::vector<SweepCell> grid_cells(const SweepGrid& grid, bool strict);

/// One --list-cells line: key, batch, group, the shared ids, run_dir, the cell's coordinates and
/// its full render settings (and `error` when it has one).
nlohmann::ordered_json cell_json(const SweepCell& cell);

}  // namespace bvhsim::study
