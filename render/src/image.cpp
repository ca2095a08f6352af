#include "bvhsim/render/image.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bvhsim/image_codecs/image_codecs.h"
#include "bvhsim/scene/texture.h"
#include "bvhsim/stats/output_file.h"

namespace bvhsim::render {
using image_codecs::PixelType;

float linear_to_srgb(float linear) {
    if (!(linear > 0.0f)) return 0.0f;  // also NaN -> 0
    if (linear >= 1.0f) return 1.0f;
    return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

std::vector<unsigned char> to_srgb8(const Image& image) {
    std::vector<unsigned char> bytes(image.size() * 3);
    for (std::size_t i = 0; i < image.size(); ++i)
        for (int c = 0; c < 3; ++c)
            bytes[i * 3 + c] = static_cast<unsigned char>(
                std::lround(255.0f * linear_to_srgb(image.pixels[i][c])));
    return bytes;
}

// Encoded in memory, then written with every write checked (output::write_whole): a full
// disk fails the command instead of leaving a cut or empty image.
void write_encoded(const std::string& path, const std::vector<unsigned char>& bytes) {
    output::write_whole(
        path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), "image");
}

void write_exr(const Image& image, const std::string& path) {
    write_encoded(path, image_codecs::image_codecs().encode_rgb(path, image.width, image.height,
                                                                PixelType::kHalf, PixelType::kFloat,
                                                                image.pixels.data(), true));
}

void write_png(const Image& image, const std::string& path, bool srgb_encode) {
    std::vector<unsigned char> bytes;
    if (srgb_encode) {
        bytes = to_srgb8(image);
    } else {
        bytes.resize(image.size() * 3);
        for (std::size_t i = 0; i < image.size(); ++i)
            for (int c = 0; c < 3; ++c)
                bytes[i * 3 + c] = static_cast<unsigned char>(
                    std::lround(255.0f * std::clamp(image.pixels[i][c], 0.0f, 1.0f)));
    }
    write_encoded(path, image_codecs::image_codecs().encode_rgb(
                            path, image.width, image.height, PixelType::kUint8, PixelType::kUint8,
                            bytes.data(), false));
}

Image read_image(const std::string& path) {
    const image_codecs::FloatFile file = image_codecs::image_codecs().read_floats(path);
    const image_codecs::Pixels<float>& in = file.pixels;
    const bool srgb = file.file_type == PixelType::kUint8;
    Image image(in.width, in.height);
    for (std::size_t i = 0; i < image.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            const float v = in.values[i * in.channels + std::min(c, in.channels - 1)];
            image.pixels[i][c] = srgb ? scene::srgb_to_linear(v) : v;
        }
    return image;
}

}  // namespace bvhsim::render
