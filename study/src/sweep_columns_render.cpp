// The sweep columns of one render pair's settings, costs, image errors and AO rays, each read
// from the LOD render's stats.json (docs/schema.json: RenderStats).
#include <cmath>

#include "sweep_column_readers.h"

namespace bvhsim::study::column_readers {

using stats::integer;
using stats::number;
using stats::text;

std::vector<SweepColumn> setting_columns() {
    return {
        {{"scene", text(), "", "built-in scene name or glTF path"}, at("scene")},
        {{"view", kName, "", "the view in effect (null: the scene's own camera)"}, at("view/name")},
        {{"mode", text(), "", "\"ao\" or \"pt\""}, at("settings/mode")},
        {{"angle", number(), "degrees", "the LOD cone half-angle T"}, at("settings/angle_degrees")},
        {{"small_angle", number(), "degrees", "the small angle of the spread schedule"},
         at("settings/small_angle_degrees")},
        {{"ao_length", kValue, "scene units", "AO ray length (null: path tracing)"},
         ao_only(at("settings/ao_length"))},
        {{"spp", integer(), "samples/pixel", ""}, at("settings/spp")},
        {{"width", integer(), "pixels", ""}, at("settings/width")},
        {{"height", integer(), "pixels", ""}, at("settings/height")}};
}

std::vector<SweepColumn> cost_columns() {
    return {{{"rays_exact", integer(), "rays", "rays the exact render traced"}, at("exact/rays")},
            {{"rays_lod", integer(), "rays", "rays the LOD render traced"}, at("lod/rays")},
            {{"box_fetches_exact", integer(), "instructions", "box node instructions, exact"},
             at("exact/box_instructions")},
            {{"tri_fetches_exact", integer(), "instructions", "triangle node instructions, exact"},
             at("exact/tri_instructions")},
            {{"fetches_exact", integer(), "reads", "node reads (stats' node_reads), exact"},
             at("exact/node_reads")},
            {{"box_fetches_lod", integer(), "instructions", "box node instructions, LOD"},
             at("lod/box_instructions")},
            {{"tri_fetches_lod", integer(), "instructions", "triangle node instructions, LOD"},
             at("lod/tri_instructions")},
            {{"range_fetches_lod", integer(), "reads", "triangle-range reads of proxy shading"},
             at("lod/range_reads")},
            {{"fetches_lod", integer(), "reads",
              "node reads: box + triangle instructions + range reads, LOD"},
             at("lod/node_reads")},
            {{"proxies_lod", integer(), "proxies", "children the extension accepted"},
             at("lod/proxies")},
            {{"relative_fetches", kValue, "", "node_reads_lod / node_reads_exact"},
             at("relative/node_reads")},
            {{"cycles_exact", kCount, "cycles", "modeled frame cycles, exact"}, at("exact/cycles")},
            {{"cycles_lod", kCount, "cycles", "modeled frame cycles, LOD"}, at("lod/cycles")},
            {{"relative_cycles", kValue, "", "cycles_lod / cycles_exact"}, at("relative/cycles")},
            {{"relative_wave_cycles", kValue, "", "LOD / exact summed wave cycles"},
             at("relative/wave_cycles")},
            {{"traversal_seconds_exact", number(), "s", "host traversal time (not reproducible)"},
             at("exact/traversal_seconds")},
            {{"traversal_seconds_lod", number(), "s", "host traversal time (not reproducible)"},
             at("lod/traversal_seconds")},
            {{"relative_time", kValue, "", "traversal_seconds_lod / traversal_seconds_exact"},
             at("relative/traversal_seconds")}};
}

namespace {

Json tan_of_angle(const RowSource& source) {
    constexpr double kPi = 3.14159265358979323846;
    return std::tan(lookup(source.stats, "settings/angle_degrees").get<double>() * kPi / 180.0);
}

}  // namespace

std::vector<SweepColumn> error_columns() {
    return {
        {{"rmse", kValue, "", "LOD against exact image at the same spp"}, at("error/rmse")},
        {{"relmse", kValue, "", "relative MSE, LOD against exact"}, at("error/relmse")},
        {{"relmse_eps", kValue, "", "the relmse denominator's epsilon"}, at("error/relmse_eps")},
        {{"flip_mean", kValue, "", "mean FLIP, LOD against exact"}, at("error/flip_mean")},
        {{"noise_rmse", kValue, "", "exact against exact under another seed"},
         at("noise_floor/rmse")},
        {{"noise_relmse", kValue, "", "the noise floor's relmse"}, at("noise_floor/relmse")},
        {{"noise_flip_mean", kValue, "", "the noise floor's mean FLIP"},
         at("noise_floor/flip_mean")},
        {{"tan_angle", number(), "", "tan T"}, tan_of_angle},
        {{"shadow_cone", kName, "", "path tracing: \"exact\" or \"deeper\"; AO: null"},
         pt_only(at("settings/shadow_cone"))}};
}

// From by_ray_type.ao of both renders (null for path tracing, which has no AO rays).
std::vector<SweepColumn> ao_columns() {
    const std::string exact = "exact/by_ray_type/ao/", lod = "lod/by_ray_type/ao/";
    return {
        {{"rays_ao_exact", kCount, "rays", "AO rays (by_ray_type.ao), exact"}, at(exact + "rays")},
        {{"fetches_ao_exact", kCount, "reads", "AO rays' node reads, exact"},
         at(exact + "node_reads")},
        {{"fetches_ao_lod", kCount, "reads", "AO rays' node reads, LOD"}, at(lod + "node_reads")},
        {{"relative_fetches_ao", kValue, "", "node_reads_ao_lod / node_reads_ao_exact"},
         ratio(lod + "node_reads", exact + "node_reads")},
        {{"cycles_ao_exact", kCount, "cycles", "the AO dispatch's cycles, exact"},
         at(exact + "cycles")},
        {{"cycles_ao_lod", kCount, "cycles", "the AO dispatch's cycles, LOD"}, at(lod + "cycles")},
        {{"relative_cycles_ao", kValue, "", "cycles_ao_lod / cycles_ao_exact"},
         ratio(lod + "cycles", exact + "cycles")},
        {{"ao_miss_fraction", kValue, "", "AO rays that hit nothing, exact"},
         ratio(exact + "misses", exact + "rays")},
        {{"ao_miss_fraction_lod", kValue, "", "AO rays that hit nothing, LOD"},
         ratio(lod + "misses", lod + "rays")}};
}

const std::vector<std::pair<std::string, std::string>>& renamed_columns() {
    static const std::vector<std::pair<std::string, std::string>> names = {
        {"box_fetches_exact", "box_instructions_exact"},
        {"tri_fetches_exact", "tri_instructions_exact"},
        {"fetches_exact", "node_reads_exact"},
        {"box_fetches_lod", "box_instructions_lod"},
        {"tri_fetches_lod", "tri_instructions_lod"},
        {"range_fetches_lod", "range_reads_lod"},
        {"fetches_lod", "node_reads_lod"},
        {"relative_fetches", "relative_node_reads"},
        {"fetches_ao_exact", "node_reads_ao_exact"},
        {"fetches_ao_lod", "node_reads_ao_lod"},
        {"relative_fetches_ao", "relative_node_reads_ao"}};
    return names;
}

}  // namespace bvhsim::study::column_readers
