#include "bvhsim/render/render_schema.h"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "bvhsim/render/render_fields.h"

namespace bvhsim::render {
namespace {

using stats::Field;
using stats::integer;
using stats::number;
using stats::shape;
using stats::text;

// The *_fetches keys count instructions and reads: each has a correctly named key beside it,
// which files written before it lack.
void deprecate_fetches(std::vector<Field>& fields, const std::string& suffix) {
    using Names = std::pair<const char*, const char*>;
    for (const auto& [old, now] :
         {Names{"box_fetches", "box_instructions"}, Names{"tri_fetches", "tri_instructions"},
          Names{"range_fetches", "range_reads"}, Names{"fetches", "node_reads"}}) {
        const auto named = [&fields](const std::string& name) {
            return std::find_if(fields.begin(), fields.end(),
                                [&name](const Field& f) { return f.name == name; });
        };
        if (named(old + suffix) == fields.end()) continue;
        stats::deprecate(fields, old + suffix, now + suffix);
        named(now + suffix)->required = false;
    }
}

std::vector<Field> ray_cost_fields() {
    return fields_of(cost_fields());
}

void add_costs(stats::Registry& registry) {
    registry.add({"FrameMemory",
                  "memory traffic of the timed rays (the density rule's bands: timing.density)",
                  {{"timed_rays", integer(), "rays", "rays the timing model ran"},
                   {"node_bytes", integer(), "bytes",
                    "bytes of the nodes fetched (box32 128, box16, triangle, range 64)"},
                   {"dram_bytes", integer(), "bytes", "128-byte lines read from DRAM"},
                   {"node_bytes_per_ray", number(), "bytes/ray", "node_bytes / timed_rays"},
                   {"dram_bytes_per_ray", number(), "bytes/ray", "dram_bytes / timed_rays"}}});
    registry.add({"RayCost", "the work of one kind of ray at one bounce", ray_cost_fields()});
    std::vector<Field> by_type = ray_cost_fields();
    by_type.push_back({"by_bounce", stats::map_of("RayCost"), "",
                       "the same per bounce, keyed by the bounce number"});
    registry.add({"RayTypeCost", "the work of one kind of ray", by_type});
    std::vector<Field> render = ray_cost_fields();
    render.push_back({"by_ray_type", stats::map_of("RayTypeCost"), "",
                      "keyed by ray type: camera, ao, bounce, shadow"});
    render.push_back({"render_seconds", number(), "s", "wall time of the render"});
    render.push_back({"regime", shape("TimingRegime", true), "",
                      "what bounds the render's modeled frame; null without timing"});
    render.push_back({"memory", shape("FrameMemory", true), "",
                      "the bytes the modeled frame moved; null without timing"});
    registry.add({"RenderCost", "the work of one render, in total and by ray type", render});
}

void add_errors(stats::Registry& registry) {
    const std::vector<Field> metrics = {
        {"rmse", number(), "", "root mean square error of linear RGB"},
        {"relmse", number(), "", "mean of (a - b)^2 / (b^2 + relmse_eps)"},
        {"relmse_eps", number(), "", "the relmse's epsilon"},
        {"flip_mean", number(true), "", "mean HDR-FLIP (AO: LDR-FLIP); null without FLIP"}};
    registry.add({"ImageError", "one image against another", metrics});
    registry.add({"ErrorCi95",
                  "95 % confidence half-widths over the seeds",
                  {{"rmse", number(), "", ""},
                   {"relmse", number(), "", ""},
                   {"flip_mean", number(true), "", ""},
                   {"mean_bias", number(), "", ""}}});
    std::vector<Field> mean = metrics;
    mean.push_back({"mean_bias", number(), "", "mean of (image - reference), signed"});
    mean.push_back({"seeds", integer(), "seeds", "renders averaged (--seeds)"});
    mean.push_back({"ci95", shape("ErrorCi95", true), "", "null for one seed"});
    registry.add(
        {"ErrorVsReference", "the mean error of the seeds' renders against the reference", mean});
    registry.add({"ErrorsVsReference",
                  "exact and LOD renders against the converged reference",
                  {{"exact", shape("ErrorVsReference"), "", ""},
                   {"lod", shape("ErrorVsReference"), "", ""}}});
    std::vector<Field> bias = metrics;
    bias.push_back({"spp", integer(), "samples/pixel", "the LOD render's spp (--bias-spp)"});
    bias.push_back({"mean_bias", number(), "", "mean of (LOD - reference), signed"});
    registry.add({"LodBias", "a high-spp LOD render against the reference: the LOD's bias", bias});
    registry.add({"ReferenceInfo",
                  "the converged reference image",
                  {{"spp", integer(), "samples/pixel", "--reference-spp"},
                   {"seed", integer(), "", "its random seed"},
                   {"key", text(), "", "its cache key (out/cache)"},
                   {"reused", stats::boolean(), "", "read from the cache instead of rendered"},
                   {"image", text(), "", "file name in the render directory"}}});
}

void add_settings(stats::Registry& registry) {
    registry.add(
        {"RenderSettings",
         "the render's settings (AO or path-tracing fields by mode)",
         {{"mode", text(), "", "\"ao\" or \"pt\""},
          {"width", integer(), "pixels", ""},
          {"height", integer(), "pixels", ""},
          {"spp", integer(), "samples/pixel", ""},
          {"seed", integer(), "", "random seed"},
          {"angle_degrees", number(), "degrees", "the LOD cone half-angle T"},
          {"small_angle_degrees", number(), "degrees", "the small angle of the spread schedule"},
          lod_policy_field(),
          {"origin_offset", number(), "scene diagonals", "secondary ray origin offset"},
          {"ao_rays", integer(), "rays/pixel sample", "AO only", false},
          {"ao_length", number(), "scene units", "AO only", false},
          {"ao_width", number(), "scene units", "AO only: the cone radius at the origin", false},
          {"max_bounces", integer(), "bounces", "path tracing only", false},
          {"rr_start_bounce", integer(), "bounce", "path tracing only: Russian roulette", false},
          {"specular_roughness", number(), "", "path tracing only", false},
          {"area_weighted", stats::boolean(), "", "path tracing only: light sampling", false},
          {"specular_layer", stats::boolean(), "", "path tracing only", false},
          {"shadow_cone", text(), "", "path tracing only: \"exact\" or \"deeper\"", false},
          {"environment", text(), "",
           "path tracing only: what escaped rays gather, \"none\", \"uniform\" or \"image\" "
           "(\"auto\" resolved per scene)",
           false},
          {"environment_radiance", stats::array_of("number"), "radiance",
           "path tracing only: the uniform environment's R, G, B", false},
          {"environment_file", text(), "", "path tracing only: the lat-long image", false},
          {"environment_fingerprint", text(), "", "path tracing only: of the image's texels",
           false},
          {"default_sky", stats::boolean(), "",
           "path tracing only: the default sky lights a scene that has no light of its own",
           false}}});
    registry.add({"View",
                  "where the camera stood",
                  {{"name", text(), "", "view name, \"camera\", \"gltf:N\" or \"framing\""},
                   {"eye", stats::array_of("number"), "scene units", "x, y, z"},
                   {"target", stats::array_of("number"), "scene units", "x, y, z"},
                   {"fov_degrees", number(), "degrees", "vertical field of view"}}});
}

void add_outputs(stats::Registry& registry) {
    std::vector<Field> images;
    for (const char* name :
         {"exact_exr", "exact_png", "lod_exr", "lod_png", "noise_floor_exr", "noise_floor_png",
          "difference", "difference_noise_floor", "heatmap_box_exact", "heatmap_box_lod",
          "heatmap_tri_exact", "heatmap_tri_lod"})
        images.push_back({name, text(), "", "file name in the render directory"});
    for (const char* name : {"flip_lod", "flip_noise_floor", "reference_exr", "reference_png"})
        images.push_back({name, text(), "", "file name; only when written", false});
    registry.add({"RenderImages", "the images of a render directory", images});
    std::vector<Field> scale = {
        {"box_fetches_per_pixel", number(), "instructions/pixel", ""},
        {"tri_fetches_per_pixel", number(), "instructions/pixel", ""},
        {"box_instructions_per_pixel", number(), "instructions/pixel", "box node instructions"},
        {"tri_instructions_per_pixel", number(), "instructions/pixel",
         "triangle node instructions"}};
    deprecate_fetches(scale, "_per_pixel");
    registry.add({"HeatmapScale", "the heatmaps' full-scale values (the exact render's)", scale});
    const std::vector<Field> relative = fields_of(relative_fields());
    registry.add({"RelativeCost", "LOD / exact", relative});
    registry.add(
        {"DispatchCounts",
         "dispatches per frame",
         {{"exact", integer(), "dispatches", ""}, {"lod", integer(), "dispatches", "", false}}});
    registry.add({"RenderTiming",
                  "how the renders' frames were timed",
                  {{"gpu_scale", number(), "fraction", "the modeled fraction of the GPU"},
                   {"compute_units", integer(), "CUs", ""},
                   {"shader_arrays", integer(), "arrays", ""},
                   {"wave_slots", integer(), "waves", ""},
                   {"dram_bandwidth_gb_per_s", number(), "GB/s", ""},
                   {"dispatch", text(), "", "wave distribution"},
                   {"caches", text(), "", "warm across the frame or cold per dispatch"},
                   {"dispatches", shape("DispatchCounts"), "", ""},
                   {"frame", text(), "", "what a frame's dispatches are"},
                   {"config", shape("TimingConfig"), "", "the timing configuration"},
                   {"by_bounce", stats::array_of("BounceCycles"), "",
                    "per bounce index, in order; the cycles sum to the frame's"},
                   {"density", shape("TimingDensity"), "", "the rays the model timed"}}});
    registry.add(
        {"BounceCycles",
         "bounce b's dispatches: its camera (b = 0) or bounce rays and its shadow rays (AO: 0 the "
         "camera rays, 1 the AO rays)",
         {{"bounce", integer(), "", "the bounce index"},
          {"cycles_exact", integer(true), "cycles", "null where not timed"},
          {"cycles_lod", integer(true), "cycles", "null where not timed"},
          {"relative_cycles", number(true), "ratio", "cycles_lod / cycles_exact"},
          {"rays_exact", integer(), "rays", "the render's own rays of that bounce"},
          {"rays_lod", integer(), "rays", "the render's own rays of that bounce"}}});
    registry.add({"TimingDensity",
                  "which rays the timing model timed (isa_model/timing/README.md, \"Ray density\")",
                  {{"rule", text(), "",
                    "\"frame\": bands of the 1920x1080-density frame; \"run\": the run's own"},
                   {"frame_width", integer(), "pixels", "the frame the bands are cut from"},
                   {"frame_height", integer(), "pixels", ""},
                   {"bands", integer(), "", "bands of whole rows"},
                   {"timed_pixels", integer(), "pixels", "pixels whose rays are timed"},
                   {"warm_pixels", integer(), "pixels", "pixels whose rays only warm the caches"},
                   {"frame_share", number(), "fraction", "timed pixels / frame pixels"}}});
}

void add_stats(stats::Registry& registry) {
    registry.add({"SceneLights",
                  "the scene's lights (docs/traversal.md §5)",
                  {{"punctual", integer(), "lights", "KHR_lights_punctual lights placed by nodes"},
                   {"emissive_triangles", integer(), "triangles", "area lights"}}});
    registry.add(
        {"RenderStats",
         "stats.json of a render directory (bvhsim render, sweep runs)",
         {{"scene", text(), "", "scene name or file"},
          {"triangles", integer(), "triangles", ""},
          {"bvh_format", text(), "",
           "node formats of the BVH: \"radv\", \"amdvlk\" or their settings"},
          {"backend", text(), "", "\"cpu\" or \"opencl\""},
          {"settings", shape("RenderSettings"), "", ""},
          {"noise_floor_seed", integer(), "", "the exact render's second seed"},
          {"exact", shape("RenderCost"), "", "the exact instruction's render"},
          {"lod", shape("RenderCost"), "", "the extended instruction's render"},
          {"noise_floor_render", shape("RenderCost"), "", "the exact render, another seed"},
          {"relative", shape("RelativeCost"), "", "LOD / exact"},
          {"timing", shape("RenderTiming", true), "", "null without timing"},
          {"error", shape("ImageError"), "", "LOD against exact, same random numbers"},
          {"noise_floor", shape("ImageError"), "", "exact against exact, another seed"},
          {"heatmap_scale", shape("HeatmapScale"), "", ""},
          {"difference_gain", number(), "", "the difference images' gain"},
          {"area_sampler_bytes", integer(), "bytes", "the light sampler's tables"},
          {"lights", shape("SceneLights"), "", "what lights the scene", false},
          {"images", shape("RenderImages"), "", ""},
          {"view", shape("View"), "", "the view rendered", false},
          {"reference", shape("ReferenceInfo"), "", "with --reference-spp", false},
          {"vs_reference", shape("ErrorsVsReference"), "", "with --reference-spp", false},
          {"lod_bias", shape("LodBias"), "", "with --bias-spp", false},
          {"sensitivity", shape("SensitivityBand"), "", "with --sensitivity", false},
          {"warnings", stats::array_of("string"), "", "what the user should know"}}});
}

}  // namespace

void add_render_shapes(stats::Registry& registry) {
    add_costs(registry);
    add_errors(registry);
    add_settings(registry);
    add_outputs(registry);
    add_stats(registry);
}

stats::Field lod_policy_field() {
    return {"lod_policy", stats::text(), "",
            "the LOD acceptance policy, canonical NAME[:PARAM=V,...] (docs/lod_policies.md); "
            "absent (older files): paper",
            false};
}

}  // namespace bvhsim::render
