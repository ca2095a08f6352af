#include "bvhsim/study/sweep_schema.h"

#include "bvhsim/render/render_schema.h"

namespace bvhsim::study {
namespace {

using stats::Field;
using stats::integer;
using stats::number;
using stats::text;

// Measured quantities are null where the render did not measure them (no timing model, no
// reference, path tracing for the AO columns).
const stats::FieldType kCount = integer(true), kValue = number(true), kName = text(true);

std::vector<Field> setting_columns() {
    return {{"scene", text(), "", "built-in scene name or glTF path"},
            {"view", kName, "", "the view in effect (null: the scene's own camera)"},
            {"mode", text(), "", "\"ao\" or \"pt\""},
            {"angle", number(), "degrees", "the LOD cone half-angle T"},
            {"small_angle", number(), "degrees", "the small angle of the spread schedule"},
            {"ao_length", kValue, "scene units", "AO ray length (null: path tracing)"},
            {"spp", integer(), "samples/pixel", ""},
            {"width", integer(), "pixels", ""},
            {"height", integer(), "pixels", ""}};
}

std::vector<Field> cost_columns() {
    return {{"rays_exact", integer(), "rays", "rays the exact render traced"},
            {"rays_lod", integer(), "rays", "rays the LOD render traced"},
            {"box_fetches_exact", integer(), "instructions", "box node instructions, exact"},
            {"tri_fetches_exact", integer(), "instructions", "triangle node instructions, exact"},
            {"fetches_exact", integer(), "reads", "node reads (stats' node_reads), exact"},
            {"box_fetches_lod", integer(), "instructions", "box node instructions, LOD"},
            {"tri_fetches_lod", integer(), "instructions", "triangle node instructions, LOD"},
            {"range_fetches_lod", integer(), "reads", "triangle-range reads of proxy shading"},
            {"fetches_lod", integer(), "reads",
             "node reads: box + triangle instructions + range reads, LOD"},
            {"proxies_lod", integer(), "proxies", "children the extension accepted"},
            {"relative_fetches", kValue, "", "fetches_lod / fetches_exact"},
            {"cycles_exact", kCount, "cycles", "modeled frame cycles, exact"},
            {"cycles_lod", kCount, "cycles", "modeled frame cycles, LOD"},
            {"relative_cycles", kValue, "", "cycles_lod / cycles_exact"},
            {"relative_wave_cycles", kValue, "", "LOD / exact summed wave cycles"},
            {"traversal_seconds_exact", number(), "s", "host traversal time (not reproducible)"},
            {"traversal_seconds_lod", number(), "s", "host traversal time (not reproducible)"},
            {"relative_time", kValue, "", "traversal_seconds_lod / traversal_seconds_exact"}};
}

std::vector<Field> error_columns() {
    return {{"rmse", kValue, "", "LOD against exact image at the same spp"},
            {"relmse", kValue, "", "relative MSE, LOD against exact"},
            {"relmse_eps", kValue, "", "the relmse denominator's epsilon"},
            {"flip_mean", kValue, "", "mean FLIP, LOD against exact"},
            {"noise_rmse", kValue, "", "exact against exact under another seed"},
            {"noise_relmse", kValue, "", "the noise floor's relmse"},
            {"noise_flip_mean", kValue, "", "the noise floor's mean FLIP"},
            {"tan_angle", number(), "", "tan T"},
            {"shadow_cone", kName, "", "path tracing: \"exact\" or \"deeper\"; AO: null"}};
}

std::vector<Field> ao_columns() {
    return {{"rays_ao_exact", kCount, "rays", "AO rays (by_ray_type.ao), exact"},
            {"fetches_ao_exact", kCount, "reads", "AO rays' node reads, exact"},
            {"fetches_ao_lod", kCount, "reads", "AO rays' node reads, LOD"},
            {"relative_fetches_ao", kValue, "", "fetches_ao_lod / fetches_ao_exact"},
            {"cycles_ao_exact", kCount, "cycles", "the AO dispatch's cycles, exact"},
            {"cycles_ao_lod", kCount, "cycles", "the AO dispatch's cycles, LOD"},
            {"relative_cycles_ao", kValue, "", "cycles_ao_lod / cycles_ao_exact"},
            {"ao_miss_fraction", kValue, "", "AO rays that hit nothing, exact"},
            {"ao_miss_fraction_lod", kValue, "", "AO rays that hit nothing, LOD"}};
}

std::vector<Field> reference_columns() {
    std::vector<Field> out = {
        {"reference_spp", kCount, "samples/pixel", "the converged reference's spp"},
        {"reference_seed", kCount, "", "the reference's seed"},
        {"reference_key", kName, "", "the reference's cache key"},
        {"reference_reused", stats::FieldType{"boolean", "", true}, "", "read from the cache"},
        {"seeds", kCount, "", "K: renders per side for the intervals"}};
    for (const char* side : {"exact", "lod"}) {
        for (const char* metric : {"rmse", "relmse", "flip_mean", "mean_bias"})
            out.push_back({std::string(side) + "_ref_" + metric, kValue, "",
                           std::string(side) + " render against the reference"});
        for (const char* metric : {"rmse", "relmse", "flip_mean", "mean_bias"})
            out.push_back({std::string(side) + "_ref_" + metric + "_ci95", kValue, "",
                           "95 % half-width over the K seeds"});
    }
    out.push_back({"lod_bias_spp", kCount, "samples/pixel", "M of the LOD bias render"});
    for (const char* metric : {"rmse", "relmse", "flip_mean", "mean_bias"})
        out.push_back({std::string("lod_bias_") + metric, kValue, "",
                       "the LOD render at M spp against the reference"});
    return out;
}

std::vector<Field> regime_columns() {
    return {{"gpu_scale", kValue, "", "the modeled GPU's share of the full GPU's CUs"},
            {"waves_per_slot_lod", kValue, "waves", "LOD waves per wave slot"},
            {"total_over_balanced_exact", kValue, "", "frame cycles over a balanced machine's"},
            {"total_over_balanced_lod", kValue, "", "frame cycles over a balanced machine's"},
            {"bound_lod", kName, "", "\"memory\", \"ray accelerator\" or \"latency\""},
            {"relative_cycles_min", kValue, "", "the sensitivity band's low end"},
            {"relative_cycles_max", kValue, "", "the sensitivity band's high end"},
            {"full_gpu_cycles_exact", kValue, "cycles", "cycles x scaled CUs / full CUs"},
            {"full_gpu_cycles_lod", kValue, "cycles", "cycles x scaled CUs / full CUs"},
            {"relative_cycles_bounce0", kValue, "",
             "LOD / exact cycles of bounce 0's dispatches (camera rays and their shadow rays; "
             "AO: the camera rays)"},
            {"relative_cycles_bounce1", kValue, "",
             "LOD / exact cycles of bounce 1's dispatches (its rays and shadow rays; AO: the AO "
             "rays)"},
            {"relative_cycles_bounce2", kValue, "", "LOD / exact cycles of bounce 2's dispatches"},
            {"relative_cycles_bounce3", kValue, "", "LOD / exact cycles of bounce 3's dispatches"},
            {"relative_cycles_bounce4plus", kValue, "",
             "LOD / exact cycles of the dispatches of bounce 4 and deeper, summed"},
            {"timing_density", kName, "", "\"frame\" or \"run\": the rays the model timed"},
            {"run_dir", text(), "", "the render's directory, relative to the table"}};
}

// After the columns that were there before node formats, so those keep their places.
std::vector<Field> format_columns() {
    return {{"bvh_format", text(), "", "node formats: \"radv\", \"amdvlk\" or their settings"},
            render::lod_policy_field()};
}

// The bytes each render's timed rays moved (stats memory), after the format columns.
std::vector<Field> memory_columns() {
    return {{"node_bytes_per_ray_exact", kValue, "bytes/ray",
             "bytes of the nodes the exact frame's timed rays fetched, per ray"},
            {"node_bytes_per_ray_lod", kValue, "bytes/ray", "the same for the LOD frame"},
            {"relative_node_bytes", kValue, "", "LOD / exact node bytes"},
            {"dram_bytes_per_ray_exact", kValue, "bytes/ray",
             "DRAM bytes of the exact frame's timed rays, per ray"},
            {"dram_bytes_per_ray_lod", kValue, "bytes/ray", "the same for the LOD frame"}};
}

// The coverage policy's counts (docs/lod_policies.md §6), after every older column.
std::vector<Field> coverage_columns() {
    return {{"proxy_passes_lod", kCount, "children",
             "coverage policy: proxies drawn out and passed by, LOD (0 under other policies; "
             "null: stats written before it)"},
            {"coverage_reads_lod", kCount, "reads",
             "coverage policy: coverage-table reads, LOD (null: stats written before it)"}};
}

std::vector<Field> row_fields() {
    std::vector<Field> row;
    for (auto part : {setting_columns, cost_columns, error_columns, ao_columns, reference_columns,
                      regime_columns, format_columns, memory_columns, coverage_columns})
        for (Field& field : part()) row.push_back(std::move(field));
    return row;
}

}  // namespace

void add_sweep_shapes(stats::Registry& registry) {
    registry.add(
        {"SweepRow", "one LOD render of a sweep, flattened from its stats.json", row_fields()});
    registry.add({"SweepTable",
                  "table.json of bvhsim sweep",
                  {{"backend", text(), "", "the traversal backend of every cell"},
                   {"threads", integer(), "", "cpu threads (0: all cores)"},
                   {"base_settings", stats::shape("RenderSettings"), "", "what every cell shares"},
                   {"columns", stats::array_of("string"), "", "the SweepRow fields in order"},
                   {"rows", stats::array_of("SweepRow"), "", "one per cell, in grid order"}}});
}

const std::vector<std::string>& sweep_columns() {
    static const std::vector<std::string> columns = [] {
        std::vector<std::string> names;
        for (const Field& field : row_fields()) names.push_back(field.name);
        return names;
    }();
    return columns;
}

}  // namespace bvhsim::study
