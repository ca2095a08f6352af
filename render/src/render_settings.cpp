#include "bvhsim/render/render_settings.h"

#include <cmath>
#include <stdexcept>

namespace bvhsim::render {

namespace {

// The spelling of each value of a two-valued setting, as options and stats.json write it.
template <typename Enum>
struct Spelling {
    Enum value;
    const char* name;
};
constexpr Spelling<RenderMode> kModes[] = {{RenderMode::kAo, "ao"}, {RenderMode::kPt, "pt"}};
constexpr Spelling<ShadowCone> kShadowCones[] = {{ShadowCone::kExact, "exact"},
                                                 {ShadowCone::kDeeper, "deeper"}};

template <typename Enum>
const char* name_of(const Spelling<Enum> (&spellings)[2], Enum value) {
    return spellings[0].value == value ? spellings[0].name : spellings[1].name;
}

template <typename Enum>
Enum parse_spelling(const Spelling<Enum> (&spellings)[2], const std::string& name,
                    const char* what) {
    for (const auto& spelling : spellings)
        if (name == spelling.name) return spelling.value;
    throw std::invalid_argument("unknown " + std::string(what) + " '" + name + "' (" +
                                spellings[0].name + " or " + spellings[1].name + ")");
}

}  // namespace

const char* mode_name(RenderMode mode) {
    return name_of(kModes, mode);
}

RenderMode parse_mode(const std::string& name) {
    return parse_spelling(kModes, name, "render mode");
}

const char* shadow_cone_name(ShadowCone cone) {
    return name_of(kShadowCones, cone);
}

ShadowCone parse_shadow_cone(const std::string& name) {
    return parse_spelling(kShadowCones, name, "shadow cone");
}

std::shared_ptr<const traversal::AreaWeightedSampler> make_area_sampler(
    const scene::Scene& scene, const bvh::BvhImage& image) {
    std::vector<float> areas(image.triangle_count());
    for (size_t i = 0; i < areas.size(); ++i) {
        const uint32_t t = image.triangle_order[i];
        const glm::vec3 a = scene.vertex(t, 0), b = scene.vertex(t, 1), c = scene.vertex(t, 2);
        areas[i] = 0.5f * glm::length(glm::cross(b - a, c - a));
    }
    return std::make_shared<const traversal::AreaWeightedSampler>(areas);
}

void check_settings(const RenderSettings& s) {
    auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
    if (s.width < 1 || s.height < 1 || s.width > 16384 || s.height > 16384)
        fail("the image size must be 1..16384 in each dimension");
    if (s.spp < 1 || s.spp > 65536) fail("spp must be in 1..65536");
    traversal::check_policy(s.policy);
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
