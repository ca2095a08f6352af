#include "bvhsim/study/sweep_table.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "bvhsim/render/output_dir.h"
#include "bvhsim/study/sweep_schema.h"

namespace bvhsim::study {
namespace {

using Json = nlohmann::ordered_json;

// `object[key]` when present, else null (const json must not index a missing key).
Json field(const Json& object, const char* key) {
    return object.is_object() && object.contains(key) ? object[key] : Json(nullptr);
}

Json ratio_or_null(const Json& num, const Json& den) {
    if (!num.is_number() || !den.is_number() || !(den.get<double>() > 0.0)) return nullptr;
    return num.get<double>() / den.get<double>();
}

// The AO-only columns, from by_ray_type.ao of both renders (null for path tracing).
void add_ao_columns(const Json& stats, Json& row) {
    const Json e = field(field(stats["exact"], "by_ray_type"), "ao");
    const Json l = field(field(stats["lod"], "by_ray_type"), "ao");
    row["rays_ao_exact"] = field(e, "rays");
    row["fetches_ao_exact"] = field(e, "node_reads");
    row["fetches_ao_lod"] = field(l, "node_reads");
    row["relative_fetches_ao"] = ratio_or_null(field(l, "node_reads"), field(e, "node_reads"));
    row["cycles_ao_exact"] = field(e, "cycles");
    row["cycles_ao_lod"] = field(l, "cycles");
    row["relative_cycles_ao"] = ratio_or_null(field(l, "cycles"), field(e, "cycles"));
    row["ao_miss_fraction"] = ratio_or_null(field(e, "misses"), field(e, "rays"));
    row["ao_miss_fraction_lod"] = ratio_or_null(field(l, "misses"), field(l, "rays"));
}

// The reference columns: prefix_rmse, ..., prefix_mean_bias and their _ci95.
void add_reference_columns(const Json& stats, Json& row) {
    const Json ref = field(stats, "reference");
    row["reference_spp"] = field(ref, "spp");
    row["reference_seed"] = field(ref, "seed");
    row["reference_key"] = field(ref, "key");
    row["reference_reused"] = field(ref, "reused");
    const Json vs = field(stats, "vs_reference");
    row["seeds"] = field(field(vs, "exact"), "seeds");
    for (const char* side : {"exact", "lod"}) {
        const Json errors = field(vs, side);
        const Json ci = field(errors, "ci95");
        for (const char* metric : {"rmse", "relmse", "flip_mean", "mean_bias"}) {
            const std::string name = std::string(side) + "_ref_" + metric;
            row[name] = field(errors, metric);
            row[name + "_ci95"] = field(ci, metric);
        }
    }
    const Json bias = field(stats, "lod_bias");
    for (const char* metric : {"spp", "rmse", "relmse", "flip_mean", "mean_bias"})
        row[std::string("lod_bias_") + metric] = field(bias, metric);
}

// A key of a render's regime object, or null (no timing).
Json regime_value(const Json& render, const char* key) {
    return field(field(render, "regime"), key);
}

// sensitivity.relative_cycles.<key>, or null without --sensitivity.
Json band_value(const Json& stats, const char* key) {
    return field(field(field(stats, "sensitivity"), "relative_cycles"), key);
}

// The regime and band columns.
void add_timing_columns(const Json& stats, Json& row) {
    row["gpu_scale"] = field(field(stats, "timing"), "gpu_scale");
    row["waves_per_slot_lod"] = regime_value(stats["lod"], "waves_per_slot");
    row["total_over_balanced_exact"] = regime_value(stats["exact"], "total_over_balanced");
    row["total_over_balanced_lod"] = regime_value(stats["lod"], "total_over_balanced");
    row["bound_lod"] = regime_value(stats["lod"], "bound");
    row["relative_cycles_min"] = band_value(stats, "min");
    row["relative_cycles_max"] = band_value(stats, "max");
    const Json timing = field(stats, "timing");
    const Json scaled = field(timing, "compute_units");
    const Json full = field(field(field(timing, "config"), "gpu"), "compute_units");
    for (const char* side : {"exact", "lod"}) {
        const Json cycles = field(stats[side], "cycles");
        const bool known = cycles.is_number() && scaled.is_number() && full.is_number() &&
                           full.get<double>() > 0.0;
        row[std::string("full_gpu_cycles_") + side] =
            known ? Json(cycles.get<double>() * scaled.get<double>() / full.get<double>())
                  : Json(nullptr);
    }
}

// relative_cycles_bounce0..3 and _bounce4plus from timing.by_bounce (null without timing or
// where a bounce has no timed dispatch in both renders).
void add_bounce_columns(const Json& stats, Json& row) {
    constexpr int kDeepest = 4;  // bounces from here on share one column
    double exact[kDeepest + 1] = {}, lod[kDeepest + 1] = {};
    bool known[kDeepest + 1] = {};
    const Json by_bounce = field(field(stats, "timing"), "by_bounce");
    if (by_bounce.is_array())
        for (const Json& entry : by_bounce) {
            if (!entry["cycles_exact"].is_number() || !entry["cycles_lod"].is_number()) continue;
            const int b = std::min(entry["bounce"].get<int>(), kDeepest);
            exact[b] += entry["cycles_exact"].get<double>();
            lod[b] += entry["cycles_lod"].get<double>();
            known[b] = true;
        }
    for (int b = 0; b <= kDeepest; ++b) {
        const std::string name =
            "relative_cycles_bounce" + std::to_string(b) + (b == kDeepest ? "plus" : "");
        row[name] = known[b] && exact[b] > 0.0 ? Json(lod[b] / exact[b]) : Json(nullptr);
    }
    row["timing_density"] = field(field(field(stats, "timing"), "density"), "rule");
}

// The memory columns from each render's memory object (null without timing).
void add_memory_columns(const Json& stats, Json& row) {
    const Json exact = field(stats["exact"], "memory");
    const Json lod = field(stats["lod"], "memory");
    row["node_bytes_per_ray_exact"] = field(exact, "node_bytes_per_ray");
    row["node_bytes_per_ray_lod"] = field(lod, "node_bytes_per_ray");
    row["relative_node_bytes"] =
        ratio_or_null(field(lod, "node_bytes"), field(exact, "node_bytes"));
    row["dram_bytes_per_ray_exact"] = field(exact, "dram_bytes_per_ray");
    row["dram_bytes_per_ray_lod"] = field(lod, "dram_bytes_per_ray");
}

}  // namespace

nlohmann::ordered_json make_row(const nlohmann::ordered_json& stats, const std::string& run_dir) {
    const auto& s = stats["settings"];
    const auto& e = stats["exact"];
    const auto& l = stats["lod"];
    const bool ao = s["mode"] == "ao";
    Json row = {
        {"scene", stats["scene"]},
        {"view", stats.contains("view") ? stats["view"]["name"] : nlohmann::ordered_json()},
        {"mode", s["mode"]},
        {"angle", s["angle_degrees"]},
        {"small_angle", s["small_angle_degrees"]},
        {"ao_length", ao ? s["ao_length"] : nlohmann::ordered_json(nullptr)},
        {"spp", s["spp"]},
        {"width", s["width"]},
        {"height", s["height"]},
        {"rays_exact", e["rays"]},
        {"rays_lod", l["rays"]},
        {"box_fetches_exact", e["box_instructions"]},
        {"tri_fetches_exact", e["tri_instructions"]},
        {"fetches_exact", e["node_reads"]},
        {"box_fetches_lod", l["box_instructions"]},
        {"tri_fetches_lod", l["tri_instructions"]},
        {"range_fetches_lod", l["range_reads"]},
        {"fetches_lod", l["node_reads"]},
        {"proxies_lod", l["proxies"]},
        {"relative_fetches", stats["relative"]["node_reads"]},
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
        {"noise_flip_mean", stats["noise_floor"]["flip_mean"]}};
    constexpr double kPi = 3.14159265358979323846;
    row["tan_angle"] = std::tan(s["angle_degrees"].get<double>() * kPi / 180.0);
    row["shadow_cone"] = ao ? Json(nullptr) : field(s, "shadow_cone");
    add_ao_columns(stats, row);
    add_reference_columns(stats, row);
    add_timing_columns(stats, row);
    add_bounce_columns(stats, row);
    row["run_dir"] = run_dir;
    row["bvh_format"] = stats.value("bvh_format", std::string("radv"));
    row["lod_policy"] = s.value("lod_policy", std::string("paper"));  // older stats: paper
    add_memory_columns(stats, row);
    // Appended after the memory columns (the row's order is the table's column order); stats
    // written before the coverage policy have neither: null.
    row["proxy_passes_lod"] = field(l, "proxy_passes");
    row["coverage_reads_lod"] = field(l, "coverage_reads");
    return row;
}

std::string csv_cell(const nlohmann::ordered_json& value) {
    if (value.is_null()) return "";
    if (value.is_string()) return value.get<std::string>();
    return value.dump();
}

void write_tables(const std::filesystem::path& dir, const nlohmann::ordered_json& meta,
                  nlohmann::ordered_json rows) {
    nlohmann::ordered_json table = meta;
    const std::vector<std::string>& columns = sweep_columns();
    // A row recorded before its last columns existed (the coverage counts, appended without a
    // new cell format) reads them as null.
    for (auto& row : rows)
        for (const std::string& column : columns)
            if (!row.contains(column)) row[column] = nullptr;
    table["columns"] = columns;
    table["rows"] = rows;
    render::write_file_atomically(dir / "table.json", table.dump(2) + '\n');
    std::ostringstream csv;
    for (size_t i = 0; i < columns.size(); ++i) csv << (i ? "," : "") << columns[i];
    csv << '\n';
    for (const auto& row : rows) {
        for (size_t i = 0; i < columns.size(); ++i)
            csv << (i ? "," : "") << csv_cell(row[columns[i]]);
        csv << '\n';
    }
    render::write_file_atomically(dir / "table.csv", csv.str());
}

std::filesystem::path cell_record_path(const std::filesystem::path& dir, const std::string& key) {
    return dir / "cells" / key / "row.json";
}

void write_cell_record(const std::filesystem::path& dir, const nlohmann::ordered_json& record) {
    const auto file = cell_record_path(dir, record["key"].get<std::string>());
    std::error_code error;
    std::filesystem::create_directories(file.parent_path(), error);
    if (error) throw std::runtime_error("cannot create " + file.parent_path().string());
    render::write_file_atomically(file, record.dump(2) + '\n');
}

nlohmann::ordered_json read_cell_record(const std::filesystem::path& dir, const std::string& key,
                                        const std::string& name) {
    const auto file = cell_record_path(dir, key);
    std::ifstream in(file);
    if (!in)
        throw std::invalid_argument("cell " + name + " (" + key + ") has no result in " +
                                    (dir / "cells").string() + " (run it with --cell " + key + ")");
    const auto record = nlohmann::ordered_json::parse(in, nullptr, false);
    if (record.is_discarded() || !record.is_object() || record.value("key", "") != key ||
        !record.contains("row") || !record["row"].is_object() || !record.contains("backend"))
        throw std::invalid_argument("cell " + name + " (" + key + "): " + file.string() +
                                    " is not a complete cell record");
    return record;
}

}  // namespace bvhsim::study
