// image.h: linear RGB float images, and writing them through OpenImageIO (docs/architecture.md §1:
// EXR linear, PNG sRGB-encoded, IEC 61966-2-1).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace bvhsim::render {

/// Row-major (y down) RGB, linear radiance (or display values for heatmaps: see write_png).
struct Image {
    int width = 0;
    int height = 0;
    std::vector<glm::vec3> pixels;

    Image() = default;
    Image(int w, int h, glm::vec3 fill = glm::vec3(0.0f))
        : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, fill) {}
    std::size_t size() const { return pixels.size(); }
    glm::vec3& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
    const glm::vec3& at(int x, int y) const {
        return pixels[static_cast<std::size_t>(y) * width + x];
    }
};

/// The sRGB transfer function (IEC 61966-2-1), linear -> encoded, clamped to [0, 1].
float linear_to_srgb(float linear);

/// 8-bit sRGB-encoded bytes (RGB, 3 per pixel) of a linear image: what the PNG holds.
std::vector<unsigned char> to_srgb8(const Image& image);

/// Writes a half-float OpenEXR file of the linear values. Throws std::runtime_error.
void write_exr(const Image& image, const std::string& path);

/// Writes an 8-bit PNG. `srgb_encode`: linear values are sRGB-encoded (renders); otherwise the
/// values are display values in [0, 1] written as they are (heatmaps, difference images).
void write_png(const Image& image, const std::string& path, bool srgb_encode = true);

/// Reads an image back as linear float RGB (EXR as stored, PNG decoded from sRGB). For tests.
Image read_image(const std::string& path);

}  // namespace bvhsim::render
