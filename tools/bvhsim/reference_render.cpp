#include "reference_render.h"

#include <cstdio>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "bvhsim/bvh/bvh_image.h"
#include "bvhsim/render/reference_cache.h"
#include "bvhsim/render/render_report.h"
#include "bvhsim/scene/fingerprint.h"

namespace bvhsim::cli {

void add_reference_options(OptionParser& options) {
    options
        .value("reference-spp", "N",
               "render a converged reference (exact, N spp, its own seed) and report errors "
               "against it (0 = none)",
               "0")
        .value("reference-seed", "N", "seed of the reference render",
               std::to_string(render::kDefaultReferenceSeed))
        .value("bias-spp", "M", "also render LOD at M spp against the reference (lod_bias)", "0")
        .value("seeds", "K", "repeat exact and LOD under K seeds for 95 % intervals", "1")
        .value("cache-dir", "DIR", "where references are cached by content key", "out/cache");
}

ReferenceOptions reference_options_from(const OptionParser& options,
                                        const render::RenderSettings& settings) {
    ReferenceOptions out;
    out.spp = static_cast<int>(options.get_int_in("reference-spp", 0, 65536));
    out.seed = static_cast<uint32_t>(options.get_int_in("reference-seed", 0, 0xffffffffLL));
    out.bias_spp = static_cast<int>(options.get_int_in("bias-spp", 0, 65536));
    out.seeds = static_cast<int>(options.get_int_in("seeds", 1, 64));
    out.cache_dir = options.get("cache-dir");
    if (out.cache_dir.empty()) throw UsageError("--cache-dir must not be empty");
    if (!out.enabled() && (out.bias_spp > 0 || out.seeds > 1))
        throw UsageError("--bias-spp and --seeds need --reference-spp");
    if (!out.enabled()) return out;
    if (out.seed == render::noise_floor_seed(settings.seed))
        throw UsageError("--reference-seed equals the noise floor's seed; choose another");
    for (int i = 0; i < out.seeds; ++i)
        if (out.seed == repetition_seed(settings.seed, i))
            throw UsageError(
                "--reference-seed must differ from the render seeds (--seed .. "
                "--seed + K - 1)");
    return out;
}

namespace {

// The scene, BVH and camera part of a cached render's key.
nlohmann::ordered_json scene_key_json(const RenderSession& session) {
    const scene::Scene& scene = *session.context.scene;
    const scene::Camera& camera = scene.camera;
    auto vec = [](glm::vec3 v) { return nlohmann::ordered_json::array({v.x, v.y, v.z}); };
    return {{"format", 1},
            {"scene_fingerprint", scene::fingerprint_hex(scene::scene_fingerprint(scene))},
            {"bvh_fingerprint",
             scene::fingerprint_hex(bvh::image_fingerprint(session.context.image->words))},
            {"camera",
             {{"position", vec(camera.position)},
              {"look_direction", vec(camera.look_direction)},
              {"up", vec(camera.up)},
              {"vertical_fov_degrees", camera.vertical_fov_degrees},
              {"aspect", camera.aspect}}}};
}

}  // namespace

std::string reference_key_text(const RenderSession& session, const render::RenderSettings& exact,
                               const ReferenceOptions& options) {
    nlohmann::ordered_json key = scene_key_json(session);
    const nlohmann::ordered_json render_part = {{"mode", render::mode_name(exact.mode)},
                                                {"width", exact.width},
                                                {"height", exact.height},
                                                {"spp", options.spp},
                                                {"seed", options.seed},
                                                {"origin_offset", exact.origin_offset}};
    for (const auto& [name, value] : render_part.items()) key[name] = value;
    // Only what changes an exact (T = 0) render: the angles, the specular-roughness cone rule,
    // proxy sampling and the shadow cone act through the LOD extension alone.
    if (exact.mode == render::RenderMode::kAo) {
        key["ao_rays"] = exact.ao_rays;
        key["ao_length"] = exact.ao_length;
        key["ao_width"] = exact.ao_width;
    } else {
        key["max_bounces"] = exact.max_bounces;
        key["rr_start_bounce"] = exact.rr_start_bounce;
        key["specular_layer"] = exact.specular_layer;
    }
    return key.dump();
}

render::RenderResult render_untimed(const RenderSession& session,
                                    const render::RenderSettings& settings, ProgressBar& bar,
                                    const std::string& label, double done_before, double total) {
    render::RenderContext context = session.context;
    context.timing = nullptr;
    context.on_batch = nullptr;
    return render_context_with_progress(context, settings, bar, label, done_before, total);
}

Reference obtain_reference(const RenderSession& session, const render::RenderSettings& exact,
                           const ReferenceOptions& options, ProgressBar& bar,
                           const std::string& label, double done_before, double total) {
    const std::string text = reference_key_text(session, exact, options);
    Reference out;
    out.info = {options.spp, options.seed, render::reference_key(text), false};
    const auto file = render::reference_file(options.cache_dir, out.info.key);
    if (auto cached = render::load_reference(file, exact.width, exact.height)) {
        out.image = std::move(*cached);
        out.info.reused = true;
        return out;
    }
    render::RenderSettings settings = exact;
    settings.spp = options.spp;
    settings.seed = options.seed;
    out.image = render_untimed(session, settings, bar, label, done_before, total).image;
    try {
        render::store_reference(file, out.image, text);
    } catch (const std::runtime_error& error) {
        throw UsageError(std::string("--cache-dir: ") + error.what());
    }
    return out;
}

std::string lod_bias_key_text(const RenderSession& session, const render::RenderSettings& bias) {
    nlohmann::ordered_json key = scene_key_json(session);
    key["kind"] = "lod_bias";
    key["settings"] = render::settings_json(bias);
    key["area_weighted"] = bias.area_weighted;
    return key.dump();
}

render::Image obtain_lod_bias(const RenderSession& session, const render::RenderSettings& lod,
                              const ReferenceOptions& options, ProgressBar& bar,
                              const std::string& label, double done_before, double total,
                              std::string& key) {
    render::RenderSettings settings = lod;
    settings.spp = options.bias_spp;
    const std::string text = lod_bias_key_text(session, settings);
    key = render::reference_key(text);
    const auto file = render::reference_file(options.cache_dir, key);
    if (auto cached = render::load_reference(file, settings.width, settings.height))
        return std::move(*cached);
    render::Image image = render_untimed(session, settings, bar, label, done_before, total).image;
    try {
        render::store_reference(file, image, text);
    } catch (const std::runtime_error& error) {
        throw UsageError(std::string("--cache-dir: ") + error.what());
    }
    return image;
}

std::vector<render::RenderResult> render_repetitions(const RenderSession& session,
                                                     const render::RenderSettings& settings,
                                                     int seeds, ProgressBar& bar,
                                                     const std::string& label, double& done,
                                                     double total) {
    std::vector<render::RenderResult> out;
    for (int i = 1; i < seeds; ++i) {
        render::RenderSettings repeat = settings;
        repeat.seed = repetition_seed(settings.seed, i);
        out.push_back(render_untimed(session, repeat, bar, label + " seed " + std::to_string(i + 1),
                                     done++, total));
    }
    return out;
}

render::ReferenceInputs reference_inputs(const Reference& reference, render::RenderMode mode,
                                         const render::RenderResult& exact,
                                         const std::vector<render::RenderResult>& exact_more,
                                         const render::RenderResult& lod,
                                         const std::vector<render::RenderResult>& lod_more,
                                         const render::Image* bias, int bias_spp) {
    render::ReferenceInputs in;
    in.reference = &reference.image;
    in.info = reference.info;
    in.mode = mode;
    in.exact.push_back(&exact.image);
    for (const auto& r : exact_more) in.exact.push_back(&r.image);
    in.lod.push_back(&lod.image);
    for (const auto& r : lod_more) in.lod.push_back(&r.image);
    if (bias) {
        in.bias = bias;
        in.bias_spp = bias_spp;
    }
    return in;
}

}  // namespace bvhsim::cli
