#include "bvhsim/render/reference_render.h"

#include <stdexcept>

#include <nlohmann/json.hpp>

#include "bvhsim/bvh/bvh_image.h"
#include "bvhsim/render/reference_cache.h"
#include "bvhsim/render/render_report.h"
#include "bvhsim/scene/fingerprint.h"

namespace bvhsim::render {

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

std::string reference_key_text(const RenderSession& session, const RenderSettings& exact,
                               const ReferenceOptions& options) {
    nlohmann::ordered_json key = scene_key_json(session);
    RenderSettings reference = exact;
    reference.spp = options.spp;
    reference.seed = options.seed;
    // Only what changes an exact (T = 0) render: the angles, the specular-roughness cone rule,
    // proxy sampling and the shadow cone act through the LOD extension alone.
    nlohmann::ordered_json settings = settings_json(reference);
    for (const char* lod_only : {"angle_degrees", "small_angle_degrees", "specular_roughness",
                                 "area_weighted", "shadow_cone", "lod_policy"})
        settings.erase(lod_only);
    for (const auto& [name, value] : settings.items()) key[name] = value;
    return key.dump();
}

RenderResult render_untimed(const RenderSession& session, const RenderSettings& settings,
                            Progress& progress, const std::string& label, double done_before,
                            double total) {
    RenderContext context = session.context;
    context.timing = nullptr;
    context.on_batch = nullptr;
    return render_context_with_progress(context, settings, progress, label, done_before, total);
}

Reference obtain_reference(const RenderSession& session, const RenderSettings& exact,
                           const ReferenceOptions& options, Progress& progress,
                           const std::string& label, double done_before, double total) {
    const std::string text = reference_key_text(session, exact, options);
    Reference out;
    out.info = {options.spp, options.seed, reference_key(text), false};
    const auto file = reference_file(options.cache_dir, out.info.key);
    if (auto cached = load_reference(file, exact.width, exact.height)) {
        out.image = std::move(*cached);
        out.info.reused = true;
        return out;
    }
    RenderSettings settings = exact;
    settings.spp = options.spp;
    settings.seed = options.seed;
    out.image = render_untimed(session, settings, progress, label, done_before, total).image;
    try {
        store_reference(file, out.image, text);
    } catch (const std::runtime_error& error) {
        throw std::runtime_error(std::string("--cache-dir: ") + error.what());
    }
    return out;
}

std::string lod_bias_key_text(const RenderSession& session, const RenderSettings& bias) {
    nlohmann::ordered_json key = scene_key_json(session);
    key["kind"] = "lod_bias";
    key["settings"] = settings_json(bias);
    // The paper's rule keeps the keys its bias renders had before policies existed.
    if (bias.policy.accept.kind == traversal::AcceptKind::kPaper)
        key["settings"].erase("lod_policy");
    key["area_weighted"] = bias.area_weighted;
    return key.dump();
}

Image obtain_lod_bias(const RenderSession& session, const RenderSettings& lod,
                      const ReferenceOptions& options, Progress& progress, const std::string& label,
                      double done_before, double total, std::string& key) {
    RenderSettings settings = lod;
    settings.spp = options.bias_spp;
    const std::string text = lod_bias_key_text(session, settings);
    key = reference_key(text);
    const auto file = reference_file(options.cache_dir, key);
    if (auto cached = load_reference(file, settings.width, settings.height))
        return std::move(*cached);
    Image image = render_untimed(session, settings, progress, label, done_before, total).image;
    try {
        store_reference(file, image, text);
    } catch (const std::runtime_error& error) {
        throw std::runtime_error(std::string("--cache-dir: ") + error.what());
    }
    return image;
}

std::vector<RenderResult> render_repetitions(const RenderSession& session,
                                             const RenderSettings& settings, int seeds,
                                             Progress& progress, const std::string& label,
                                             double& done, double total) {
    std::vector<RenderResult> out;
    for (int i = 1; i < seeds; ++i) {
        RenderSettings repeat = settings;
        repeat.seed = repetition_seed(settings.seed, i);
        out.push_back(render_untimed(session, repeat, progress,
                                     label + " seed " + std::to_string(i + 1), done++, total));
    }
    return out;
}

ReferenceInputs reference_inputs(const Reference& reference, RenderMode mode,
                                 const RenderResult& exact,
                                 const std::vector<RenderResult>& exact_more,
                                 const RenderResult& lod, const std::vector<RenderResult>& lod_more,
                                 const Image* bias, int bias_spp) {
    ReferenceInputs in;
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

}  // namespace bvhsim::render
