#include "bvhsim/render/image.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <OpenImageIO/imageio.h>

#include "bvhsim/scene/texture.h"

namespace bvhsim::render {
namespace {

void write_pixels(const std::string& path, int width, int height, OIIO::TypeDesc file_type,
                  OIIO::TypeDesc memory_type, const void* data, bool linear) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throw std::runtime_error("cannot write " + path + ": " + OIIO::geterror());
    OIIO::ImageSpec spec(width, height, 3, file_type);
    spec.attribute("oiio:ColorSpace", linear ? "Linear" : "sRGB");
    // Byte-reproducible files: OpenImageIO's OpenEXR writer stamps the current time (capDate)
    // unless DateTime is given, so it is given empty. No software or host name is written.
    spec.attribute("DateTime", "");
    if (!out->open(path, spec) || !out->write_image(memory_type, data) || !out->close())
        throw std::runtime_error("cannot write " + path + ": " + out->geterror());
}

}  // namespace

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

void write_exr(const Image& image, const std::string& path) {
    write_pixels(path, image.width, image.height, OIIO::TypeDesc::HALF, OIIO::TypeDesc::FLOAT,
                 image.pixels.data(), true);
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
    write_pixels(path, image.width, image.height, OIIO::TypeDesc::UINT8, OIIO::TypeDesc::UINT8,
                 bytes.data(), false);
}

Image read_image(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw std::runtime_error("cannot read " + path + ": " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<float> values(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, values.data()))
        throw std::runtime_error("cannot read " + path + ": " + in->geterror());
    const bool srgb = spec.format == OIIO::TypeDesc::UINT8;
    Image image(spec.width, spec.height);
    for (std::size_t i = 0; i < image.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            const float v = values[i * spec.nchannels + std::min(c, spec.nchannels - 1)];
            image.pixels[i][c] = srgb ? scene::srgb_to_linear(v) : v;
        }
    return image;
}

}  // namespace bvhsim::render
