#include "bvhsim/render/render_report.h"

#include <cmath>

#include "bvhsim/render/flip_metric.h"
#include "bvhsim/render/output_dir.h"
#include "bvhsim/render/render_fields.h"

namespace bvhsim::render {
namespace fs = std::filesystem;
namespace {

double ratio(double num, double den) {
    return den > 0.0 ? num / den : 0.0;
}

nlohmann::ordered_json ordered(const nlohmann::json& value) {
    return nlohmann::ordered_json::parse(value.dump());
}

// The bytes the timed rays made the frame move: the nodes' own bytes as the format sizes them
// and the lines DRAM served (docs/cli.md `memory`).
nlohmann::ordered_json memory_json(const timing::TimingReport& frame) {
    const auto dram = static_cast<size_t>(timing::MemoryLevel::kDram);
    const uint64_t dram_bytes = frame.cache[dram].hits * frame.config.line_bytes;
    const auto per_ray = [&](uint64_t bytes) {
        return frame.rays == 0 ? 0.0 : static_cast<double>(bytes) / static_cast<double>(frame.rays);
    };
    return {{"timed_rays", frame.rays},
            {"node_bytes", frame.node_bytes},
            {"dram_bytes", dram_bytes},
            {"node_bytes_per_ray", per_ray(frame.node_bytes)},
            {"dram_bytes_per_ray", per_ray(dram_bytes)}};
}

// The docs/cli.md keys of one render, plus the derived fetch total and the timing model's
// regime and memory traffic of the render's frame (null without timing).
nlohmann::ordered_json cost_json(const RenderResult& result) {
    nlohmann::ordered_json out = result.cost.to_json();
    out["render_seconds"] = result.render_seconds;
    out["regime"] = result.timing ? ordered(timing::regime_json(result.timing->regime()))
                                  : nlohmann::ordered_json(nullptr);
    out["memory"] = result.timing ? memory_json(*result.timing) : nlohmann::ordered_json(nullptr);
    return out;
}

// The environment's fields of the settings (docs/cli.md --environment): its kind, and what
// identifies its light (the uniform radiance, or the image file and its texels' fingerprint).
void add_environment_json(const Environment& environment, nlohmann::ordered_json& out) {
    out["environment"] = environment_kind_name(environment.kind);
    if (environment.kind == EnvironmentKind::kUniform) {
        const glm::vec3 r = environment.radiance;
        out["environment_radiance"] = {r.x, r.y, r.z};
    }
    if (environment.kind == EnvironmentKind::kImage && environment.image) {
        out["environment_file"] = environment.image->file;
        out["environment_fingerprint"] = environment.image->fingerprint;
    }
    out["default_sky"] = environment.default_sky;
}

}  // namespace

uint32_t noise_floor_seed(uint32_t seed) {
    return seed ^ 0x6e6f6973u;
}  // "nois"

RenderSettings exact_settings(RenderSettings settings) {
    settings.policy.angle_degrees = 0.0f;
    settings.policy.accept = {};  // exact rays apply no policy: one reference for them all
    return settings;
}

nlohmann::ordered_json settings_json(const RenderSettings& s) {
    nlohmann::ordered_json out = {{"mode", mode_name(s.mode)},
                                  {"width", s.width},
                                  {"height", s.height},
                                  {"spp", s.spp},
                                  {"seed", s.seed},
                                  {"angle_degrees", s.policy.angle_degrees},
                                  {"small_angle_degrees", s.policy.small_angle_degrees},
                                  {"lod_policy", s.policy.accept.name()},
                                  {"origin_offset", s.origin_offset}};
    if (s.mode == RenderMode::kAo) {
        out["ao_rays"] = s.ao_rays;
        out["ao_length"] = s.ao_length;
        out["ao_width"] = s.ao_width;
    } else {
        out["max_bounces"] = s.max_bounces;
        out["rr_start_bounce"] = s.rr_start_bounce;
        out["specular_roughness"] = s.specular_roughness;
        out["area_weighted"] = s.area_weighted;
        out["specular_layer"] = s.specular_layer;
        out["shadow_cone"] = shadow_cone_name(s.shadow_cone);
        add_environment_json(s.environment, out);
    }
    return out;
}

nlohmann::ordered_json timing_json(const timing::TimingReport& exact,
                                   const timing::TimingReport* lod) {
    const timing::TimingConfig& config = exact.config;
    nlohmann::ordered_json out = {
        {"gpu_scale", exact.gpu.scale},
        {"compute_units", exact.gpu.compute_units},
        {"shader_arrays", exact.gpu.shader_arrays},
        {"wave_slots", exact.wave_slots()},
        {"dram_bandwidth_gb_per_s", exact.gpu.dram_bandwidth_gb_per_s},
        {"dispatch", timing::wave_distribution_name(config.wave_distribution)},
        {"caches", config.warm_across_dispatches ? "warm across the frame" : "cold per dispatch"},
        {"dispatches", {{"exact", exact.dispatches}}},
        {"frame",
         "every pass (camera; AO; each bounce's rays and shadow rays) of every sample is one "
         "dispatch, in frame order, on one cache hierarchy per render"}};
    if (lod) out["dispatches"]["lod"] = lod->dispatches;
    out["config"] = ordered(config.to_json());
    return out;
}

nlohmann::ordered_json by_bounce_json(const RenderResult& exact, const RenderResult& lod) {
    const std::map<int, RayCost> e = exact.cost.by_bounce(), l = lod.cost.by_bounce();
    std::map<int, std::pair<RayCost, RayCost>> both;
    for (const auto& [bounce, cost] : e) both[bounce].first = cost;
    for (const auto& [bounce, cost] : l) both[bounce].second = cost;
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const auto& [bounce, costs] : both) {
        const auto& [x, y] = costs;
        const auto cycles = [](const RayCost& c) {
            return c.timed ? nlohmann::ordered_json(c.cycles) : nlohmann::ordered_json(nullptr);
        };
        out.push_back(
            {{"bounce", bounce},
             {"cycles_exact", cycles(x)},
             {"cycles_lod", cycles(y)},
             {"relative_cycles", x.timed && y.timed && x.cycles > 0
                                     ? nlohmann::ordered_json(ratio(static_cast<double>(y.cycles),
                                                                    static_cast<double>(x.cycles)))
                                     : nlohmann::ordered_json(nullptr)},
             {"rays_exact", x.rays},
             {"rays_lod", y.rays}});
    }
    return out;
}

nlohmann::ordered_json sensitivity_json(const RenderComparison& c) {
    if (!c.sensitivity || !c.exact->timing || !c.lod->timing) return nullptr;
    const auto& variants = *c.sensitivity;
    if (c.exact->sensitivity_cycles.size() != variants.size() ||
        c.lod->sensitivity_cycles.size() != variants.size())
        return nullptr;
    std::vector<timing::SensitivityResult> results;
    for (size_t i = 0; i < variants.size(); ++i)
        results.push_back({variants[i].parameter, variants[i].end, variants[i].value,
                           c.exact->sensitivity_cycles[i], c.lod->sensitivity_cycles[i]});
    return ordered(timing::sensitivity_json(c.exact->timing->total_cycles,
                                            c.lod->timing->total_cycles, results));
}

nlohmann::ordered_json render_stats_json(const RenderComparison& c, const RenderImages& images,
                                         const ComparisonErrors& errors) {
    const RenderResult& exact = *c.exact;
    const RenderResult& lod = *c.lod;
    nlohmann::ordered_json timing_info = nullptr;
    if (exact.timing) {
        timing_info = timing_json(*exact.timing, lod.timing ? &*lod.timing : nullptr);
        timing_info["by_bounce"] = by_bounce_json(exact, lod);
        timing_info["density"] = exact.density;
    }
    nlohmann::ordered_json stats = {
        {"scene", c.scene},
        {"triangles", c.triangles},
        {"bvh_format", c.bvh_format},
        {"backend", c.backend},
        {"settings", settings_json(c.settings)},
        {"noise_floor_seed", c.noise_seed},
        {"exact", cost_json(exact)},
        {"lod", cost_json(lod)},
        {"noise_floor_render", cost_json(*c.noise)},
        {"relative", fields_json(relative_fields(), RenderPair{exact, lod})},
        {"timing", timing_info},
        {"error", error_json(errors.lod)},
        {"noise_floor", error_json(errors.noise_floor)},
        {"heatmap_scale",
         {{"box_fetches_per_pixel", images.box_scale},
          {"tri_fetches_per_pixel", images.tri_scale},
          {"box_instructions_per_pixel", images.box_scale},
          {"tri_instructions_per_pixel", images.tri_scale}}},
        {"difference_gain", kDifferenceGain},
        {"area_sampler_bytes", c.area_sampler_bytes},
        {"lights", {{"punctual", c.punctual_lights}, {"emissive_triangles", c.emissive_triangles}}},
        {"images", images.files}};
    if (!c.view.is_null()) stats["view"] = c.view;
    if (errors.reference) {
        const nlohmann::ordered_json against_reference = reference_errors_json(*errors.reference);
        for (const auto& [key, value] : against_reference.items()) stats[key] = value;
    }
    if (auto band = sensitivity_json(c); !band.is_null()) stats["sensitivity"] = band;
    stats["warnings"] = errors.warnings;
    if (lod.cost.total().stack_overflows > 0 || exact.cost.total().stack_overflows > 0)
        stats["warnings"].push_back("traversal stack overflows occurred (see stack_overflows)");
    return stats;
}

RenderReport write_render_report(const RenderComparison& c, const fs::path& dir) {
    RenderImages images = write_render_images(c, dir);
    // One Python start for every FLIP comparison of the directory.
    const std::vector<FlipResult> flips = flip_jobs(images.flip_jobs);
    add_flip_maps(images, flips.front(), c.reference != nullptr);
    RenderReport report;
    report.errors = measure_errors(c, flips);
    report.stats = render_stats_json(c, images, report.errors);
    write_file_atomically(dir / "stats.json", report.stats.dump(2) + '\n', "stats");
    return report;
}

void count_lights(const scene::Scene& scene, RenderComparison& comparison) {
    comparison.punctual_lights = scene.lights.size();
    comparison.emissive_triangles = 0;
    for (size_t t = 0; t < scene.triangle_count(); ++t)
        comparison.emissive_triangles += scene.triangle_is_emissive(t) ? 1 : 0;
}

nlohmann::ordered_json view_json(const scene::View& view) {
    return {{"name", view.name},
            {"eye", {view.eye.x, view.eye.y, view.eye.z}},
            {"target", {view.target.x, view.target.y, view.target.z}},
            {"fov_degrees", view.fov_degrees}};
}

}  // namespace bvhsim::render
