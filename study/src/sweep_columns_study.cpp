// The sweep columns against the converged reference, of the timing model's regime, the node
// formats, the bytes the timed rays moved and the coverage policy's counts, each read from the
// LOD render's stats.json (docs/schema.json: RenderStats).
#include <algorithm>

#include "bvhsim/render/render_schema.h"
#include "sweep_column_readers.h"

namespace bvhsim::study::column_readers {

using stats::text;

namespace {

constexpr const char* kReferenceMetrics[] = {"rmse", "relmse", "flip_mean", "mean_bias"};

}  // namespace

// side_ref_<metric> and its _ci95 for both renders, then lod_bias_<metric>. In table.json each
// interval follows its metric (json_after); in the columns they follow the side's metrics.
std::vector<SweepColumn> reference_columns() {
    std::vector<SweepColumn> out = {
        {{"reference_spp", kCount, "samples/pixel", "the converged reference's spp"},
         at("reference/spp")},
        {{"reference_seed", kCount, "", "the reference's seed"}, at("reference/seed")},
        {{"reference_key", kName, "", "the reference's cache key"}, at("reference/key")},
        {{"reference_reused", stats::FieldType{"boolean", "", true}, "", "read from the cache"},
         at("reference/reused")},
        {{"seeds", kCount, "", "K: renders per side for the intervals"},
         at("vs_reference/exact/seeds")}};
    for (const std::string side : {"exact", "lod"}) {
        const std::string errors = "vs_reference/" + side + "/";
        for (const std::string metric : kReferenceMetrics)
            out.push_back(
                {{side + "_ref_" + metric, kValue, "", side + " render against the reference"},
                 at(errors + metric)});
        for (const std::string metric : kReferenceMetrics)
            out.push_back({{side + "_ref_" + metric + "_ci95", kValue, "",
                            "95 % half-width over the K seeds"},
                           at(errors + "ci95/" + metric),
                           side + "_ref_" + metric});
    }
    out.push_back({{"lod_bias_spp", kCount, "samples/pixel", "M of the LOD bias render"},
                   at("lod_bias/spp")});
    for (const std::string metric : kReferenceMetrics)
        out.push_back(
            {{"lod_bias_" + metric, kValue, "", "the LOD render at M spp against the reference"},
             at("lod_bias/" + metric)});
    return out;
}

namespace {

// cycles x the modeled CUs / the full GPU's CUs of one render (null without timing).
Reader full_gpu_cycles(const std::string& side) {
    return [cycles_path = side + "/cycles"](const RowSource& source) {
        const Json cycles = lookup(source.stats, cycles_path);
        const Json scaled = lookup(source.stats, "timing/compute_units");
        const Json full = lookup(source.stats, "timing/config/gpu/compute_units");
        const bool known = cycles.is_number() && scaled.is_number() && full.is_number() &&
                           full.get<double>() > 0.0;
        return known ? Json(cycles.get<double>() * scaled.get<double>() / full.get<double>())
                     : Json(nullptr);
    };
}

constexpr int kDeepestBounce = 4;  // bounces from here on share one column

// LOD / exact cycles of the dispatches of `bounce` (kDeepestBounce: it and deeper, summed),
// from timing.by_bounce; null without timing or where the bounce has no timed dispatch in both
// renders.
Reader bounce_ratio(int bounce) {
    return [bounce](const RowSource& source) {
        double exact = 0.0, lod = 0.0;
        bool known = false;
        const Json by_bounce = lookup(source.stats, "timing/by_bounce");
        if (by_bounce.is_array())
            for (const Json& entry : by_bounce) {
                if (!entry["cycles_exact"].is_number() || !entry["cycles_lod"].is_number())
                    continue;
                if (std::min(entry["bounce"].get<int>(), kDeepestBounce) != bounce) continue;
                exact += entry["cycles_exact"].get<double>();
                lod += entry["cycles_lod"].get<double>();
                known = true;
            }
        return known && exact > 0.0 ? Json(lod / exact) : Json(nullptr);
    };
}

}  // namespace

std::vector<SweepColumn> regime_columns() {
    return {{{"gpu_scale", kValue, "", "the modeled GPU's share of the full GPU's CUs"},
             at("timing/gpu_scale")},
            {{"waves_per_slot_lod", kValue, "waves", "LOD waves per wave slot"},
             at("lod/regime/waves_per_slot")},
            {{"total_over_balanced_exact", kValue, "", "frame cycles over a balanced machine's"},
             at("exact/regime/total_over_balanced")},
            {{"total_over_balanced_lod", kValue, "", "frame cycles over a balanced machine's"},
             at("lod/regime/total_over_balanced")},
            {{"bound_lod", kName, "", "\"memory\", \"ray accelerator\" or \"latency\""},
             at("lod/regime/bound")},
            {{"relative_cycles_min", kValue, "", "the sensitivity band's low end"},
             at("sensitivity/relative_cycles/min")},
            {{"relative_cycles_max", kValue, "", "the sensitivity band's high end"},
             at("sensitivity/relative_cycles/max")},
            {{"full_gpu_cycles_exact", kValue, "cycles", "cycles x scaled CUs / full CUs"},
             full_gpu_cycles("exact")},
            {{"full_gpu_cycles_lod", kValue, "cycles", "cycles x scaled CUs / full CUs"},
             full_gpu_cycles("lod")},
            {{"relative_cycles_bounce0", kValue, "",
              "LOD / exact cycles of bounce 0's dispatches (camera rays and their shadow rays; "
              "AO: the camera rays)"},
             bounce_ratio(0)},
            {{"relative_cycles_bounce1", kValue, "",
              "LOD / exact cycles of bounce 1's dispatches (its rays and shadow rays; AO: the AO "
              "rays)"},
             bounce_ratio(1)},
            {{"relative_cycles_bounce2", kValue, "", "LOD / exact cycles of bounce 2's dispatches"},
             bounce_ratio(2)},
            {{"relative_cycles_bounce3", kValue, "", "LOD / exact cycles of bounce 3's dispatches"},
             bounce_ratio(3)},
            {{"relative_cycles_bounce4plus", kValue, "",
              "LOD / exact cycles of the dispatches of bounce 4 and deeper, summed"},
             bounce_ratio(kDeepestBounce)},
            {{"timing_density", kName, "", "\"frame\" or \"run\": the rays the model timed"},
             at("timing/density/rule")},
            {{"run_dir", text(), "", "the render's directory, relative to the table"},
             [](const RowSource& source) { return Json(source.run_dir); }}};
}

// After the columns that were there before node formats, so those keep their places. Stats
// written before either key read as the one format and policy there was: radv, paper.
std::vector<SweepColumn> format_columns() {
    return {{{"bvh_format", text(), "", "node formats: \"radv\", \"amdvlk\" or their settings"},
             at_or("bvh_format", "radv")},
            {render::lod_policy_field(), at_or("settings/lod_policy", "paper")}};
}

// The bytes each render's timed rays moved (stats memory; null without timing), after the
// format columns.
std::vector<SweepColumn> memory_columns() {
    return {{{"node_bytes_per_ray_exact", kValue, "bytes/ray",
              "bytes of the nodes the exact frame's timed rays fetched, per ray"},
             at("exact/memory/node_bytes_per_ray")},
            {{"node_bytes_per_ray_lod", kValue, "bytes/ray", "the same for the LOD frame"},
             at("lod/memory/node_bytes_per_ray")},
            {{"relative_node_bytes", kValue, "", "LOD / exact node bytes"},
             ratio("lod/memory/node_bytes", "exact/memory/node_bytes")},
            {{"dram_bytes_per_ray_exact", kValue, "bytes/ray",
              "DRAM bytes of the exact frame's timed rays, per ray"},
             at("exact/memory/dram_bytes_per_ray")},
            {{"dram_bytes_per_ray_lod", kValue, "bytes/ray", "the same for the LOD frame"},
             at("lod/memory/dram_bytes_per_ray")}};
}

// The coverage policy's counts (docs/lod_policies.md §6), after every older column; stats
// written before the policy have neither: null.
std::vector<SweepColumn> coverage_columns() {
    return {{{"proxy_passes_lod", kCount, "children",
              "coverage policy: proxies drawn out and passed by, LOD (0 under other policies; "
              "null: stats written before it)"},
             at("lod/proxy_passes")},
            {{"coverage_reads_lod", kCount, "reads",
              "coverage policy: coverage-table reads, LOD (null: stats written before it)"},
             at("lod/coverage_reads")}};
}

}  // namespace bvhsim::study::column_readers
