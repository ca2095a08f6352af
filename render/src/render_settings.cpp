#include "bvhsim/render/render_settings.h"

#include <cmath>
#include <stdexcept>

namespace bvhsim::render {

const char* mode_name(RenderMode mode) {
    return mode == RenderMode::kAo ? "ao" : "pt";
}

RenderMode parse_mode(const std::string& name) {
    if (name == "ao") return RenderMode::kAo;
    if (name == "pt") return RenderMode::kPt;
    throw std::invalid_argument("unknown render mode '" + name + "' (ao or pt)");
}

const char* shadow_cone_name(ShadowCone cone) {
    return cone == ShadowCone::kExact ? "exact" : "deeper";
}

ShadowCone parse_shadow_cone(const std::string& name) {
    if (name == "exact") return ShadowCone::kExact;
    if (name == "deeper") return ShadowCone::kDeeper;
    throw std::invalid_argument("unknown shadow cone '" + name + "' (exact or deeper)");
}

std::shared_ptr<const lod::AreaWeightedSampler> make_area_sampler(const scene::Scene& scene,
                                                                  const bvh::BvhImage& image) {
    std::vector<float> areas(image.triangle_count());
    for (size_t i = 0; i < areas.size(); ++i) {
        const uint32_t t = image.triangle_order[i];
        const glm::vec3 a = scene.vertex(t, 0), b = scene.vertex(t, 1), c = scene.vertex(t, 2);
        areas[i] = 0.5f * glm::length(glm::cross(b - a, c - a));
    }
    return std::make_shared<const lod::AreaWeightedSampler>(areas);
}

void check_settings(const RenderSettings& s) {
    auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
    if (s.width < 1 || s.height < 1 || s.width > 16384 || s.height > 16384)
        fail("the image size must be 1..16384 in each dimension");
    if (s.spp < 1 || s.spp > 65536) fail("spp must be in 1..65536");
    lod::check_policy(s.policy);
    if (s.ao_rays < 1 || s.ao_rays > 1024) fail("AO rays per hit must be in 1..1024");
    if (!(s.ao_length > 0.0f) || !std::isfinite(s.ao_length)) fail("the AO length must be > 0");
    if (!(s.ao_width >= 0.0f) || !std::isfinite(s.ao_width)) fail("the AO width must be >= 0");
    if (s.max_bounces < 0 || s.max_bounces > 64) fail("max bounces must be in 0..64");
    if (s.rr_start_bounce < 0) fail("the Russian roulette start must be >= 0");
    if (!(s.origin_offset >= 0.0f) || !std::isfinite(s.origin_offset)) fail("bad origin offset");
}

float resolve_ao_length(const std::string& text, float scene_size) {
    if (text == "auto") return 0.1f * scene_size;
    char* end = nullptr;
    const float value = std::strtof(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !(value > 0.0f) || !std::isfinite(value))
        throw std::invalid_argument("--ao-length expects a positive length or 'auto', got '" +
                                    text + "'");
    return value;
}

}  // namespace bvhsim::render
