#include "bvhsim/render/environment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <glm/gtc/constants.hpp>

#include "bvhsim/image_codecs/image_codecs.h"
#include "bvhsim/scene/fingerprint.h"

namespace bvhsim::render {
namespace {

constexpr const char* kUniformPrefix = "uniform:";

[[noreturn]] void bad(const std::string& why) {
    throw std::invalid_argument("--environment: " + why);
}

glm::vec3 parse_radiance(const std::string& text) {
    glm::vec3 radiance(0.0f);
    std::size_t start = 0;
    for (int c = 0; c < 3; ++c) {
        const std::size_t comma = text.find(',', start);
        if ((c < 2) != (comma != std::string::npos)) bad("uniform:R,G,B takes three numbers");
        const std::string part =
            text.substr(start, comma == std::string::npos ? comma : comma - start);
        char* end = nullptr;
        const float value = std::strtof(part.c_str(), &end);
        if (part.empty() || *end != '\0' || !(value >= 0.0f) || !std::isfinite(value))
            bad("'" + part + "' is not a finite radiance >= 0");
        radiance[c] = value;
        start = comma + 1;
    }
    return radiance;
}

std::shared_ptr<const EnvironmentImage> read_image(const std::string& file) {
    std::string extension = std::filesystem::path(file).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension != ".hdr" && extension != ".exr")
        bad("expects auto, none, uniform:R,G,B or a lat-long .hdr/.exr file, got '" + file + "'");
    image_codecs::FloatFile read;
    try {
        read = image_codecs::image_codecs().read_floats(file);
    } catch (const std::exception& error) {
        bad(file + ": " + error.what());
    }
    const auto& pixels = read.pixels;
    if (pixels.width < 1 || pixels.height < 1 || pixels.channels < 1) bad(file + ": empty image");
    auto image = std::make_shared<EnvironmentImage>();
    image->width = pixels.width;
    image->height = pixels.height;
    image->file = file;
    image->texels.resize(static_cast<std::size_t>(pixels.width) * pixels.height);
    const auto channels = static_cast<std::size_t>(pixels.channels);
    for (std::size_t i = 0; i < image->texels.size(); ++i) {
        for (std::size_t c = 0; c < 3; ++c) {
            // A grey image (one or two channels) repeats its first channel.
            const float value = pixels.values[i * channels + (c < channels ? c : 0)];
            if (!(value >= 0.0f) || !std::isfinite(value))
                bad(file + ": texel " + std::to_string(i) + " is negative or not finite");
            image->texels[i][static_cast<int>(c)] = value;
        }
    }
    image->fingerprint = scene::fingerprint_hex(scene::fingerprint_of(std::span(image->texels)));
    return image;
}

// The lat-long texel a direction falls in (nearest texel; see EnvironmentImage).
glm::vec3 image_radiance(const EnvironmentImage& image, glm::vec3 d) {
    const float u = 0.5f + std::atan2(d.x, -d.z) / glm::two_pi<float>();
    const float v = std::acos(std::clamp(d.y, -1.0f, 1.0f)) / glm::pi<float>();
    const int x =
        std::clamp(static_cast<int>(u * static_cast<float>(image.width)), 0, image.width - 1);
    const int y =
        std::clamp(static_cast<int>(v * static_cast<float>(image.height)), 0, image.height - 1);
    return image.texels[static_cast<std::size_t>(y) * image.width + x];
}

}  // namespace

Environment parse_environment(const std::string& text) {
    Environment out;
    if (text == "auto") return out;
    if (text == "none") {
        out.kind = EnvironmentKind::kNone;
    } else if (text.rfind(kUniformPrefix, 0) == 0) {
        out.kind = EnvironmentKind::kUniform;
        out.radiance = parse_radiance(text.substr(std::string(kUniformPrefix).size()));
    } else {
        out.kind = EnvironmentKind::kImage;
        out.image = read_image(text);
    }
    return out;
}

Environment resolve_environment(const Environment& requested, bool scene_has_light) {
    if (requested.kind != EnvironmentKind::kAuto) return requested;
    Environment out;
    if (scene_has_light) {
        out.kind = EnvironmentKind::kNone;
    } else {
        out.kind = EnvironmentKind::kUniform;
        out.radiance = kDefaultSkyRadiance;
        out.default_sky = true;
    }
    return out;
}

glm::vec3 environment_radiance(const Environment& environment, glm::vec3 direction) {
    switch (environment.kind) {
        case EnvironmentKind::kUniform:
            return environment.radiance;
        case EnvironmentKind::kImage:
            return image_radiance(*environment.image, direction);
        case EnvironmentKind::kAuto:
        case EnvironmentKind::kNone:
            break;
    }
    return glm::vec3(0.0f);
}

const char* environment_kind_name(EnvironmentKind kind) {
    switch (kind) {
        case EnvironmentKind::kAuto:
            return "auto";
        case EnvironmentKind::kNone:
            return "none";
        case EnvironmentKind::kUniform:
            return "uniform";
        case EnvironmentKind::kImage:
            return "image";
    }
    return "auto";
}

std::string default_sky_warning(const std::string& scene_name) {
    char radiance[64];
    std::snprintf(radiance, sizeof radiance, "%g,%g,%g", kDefaultSkyRadiance.x,
                  kDefaultSkyRadiance.y, kDefaultSkyRadiance.z);
    return "scene '" + scene_name +
           "' has no light (no emissive surface, no KHR_lights_punctual light): path tracing it "
           "under the default sky, uniform:" +
           radiance + " (--environment to choose)";
}

}  // namespace bvhsim::render
