// gltf_image_loader.cpp: OpenImageIO as tinygltf's image decoder (see gltf_image_loader.h).
#include "scene/gltf_image_loader.h"

#include <cstring>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <tiny_gltf.h>

namespace bvhsim::scene {

namespace {

/// OpenImageIO picks its reader by file extension; glTF images are PNG or JPEG (glTF 2.0
/// spec §3.8.2 "Images"), told apart by their magic bytes. Other formats are tried by name.
std::string pseudo_file_name(const tinygltf::Image& image, const unsigned char* bytes, int size) {
    if (size >= 8 && std::memcmp(bytes, "\x89PNG\r\n\x1a\n", 8) == 0) return "image.png";
    if (size >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff) return "image.jpg";
    const auto dot = image.uri.find_last_of('.');
    if (dot != std::string::npos && image.uri.find("data:") != 0)
        return "image" + image.uri.substr(dot);
    return "image.png";
}

/// Expands 1..4 channels to RGBA (grey -> RGB, missing alpha -> opaque).
std::vector<unsigned char> to_rgba(const std::vector<unsigned char>& pixels, int channels,
                                   std::size_t texel_count) {
    std::vector<unsigned char> rgba(texel_count * 4);
    for (std::size_t i = 0; i < texel_count; ++i) {
        const unsigned char* in = &pixels[i * channels];
        unsigned char* out = &rgba[i * 4];
        const bool grey = channels <= 2;
        out[0] = in[0];
        out[1] = grey ? in[0] : in[1];
        out[2] = grey ? in[0] : in[2];
        out[3] = channels == 2 ? in[1] : channels == 4 ? in[3] : 255;
    }
    return rgba;
}

}  // namespace

bool load_image_with_oiio(tinygltf::Image* image, int image_index, std::string* error,
                          std::string* /*warning*/, int /*required_width*/, int /*required_height*/,
                          const unsigned char* bytes, int size, void* /*user_data*/) {
    const std::string prefix = "image " + std::to_string(image_index) + ": ";
    if (bytes == nullptr || size <= 0) {
        if (error) *error += prefix + "no image data";
        return false;
    }
    OIIO::Filesystem::IOMemReader reader(bytes, static_cast<std::size_t>(size));
    auto input = OIIO::ImageInput::open(pseudo_file_name(*image, bytes, size), nullptr, &reader);
    if (!input) {
        if (error) *error += prefix + "OpenImageIO cannot decode it (" + OIIO::geterror() + ")";
        return false;
    }
    const OIIO::ImageSpec& spec = input->spec();
    const int channels = std::min(spec.nchannels, 4);
    if (spec.width <= 0 || spec.height <= 0 || spec.width > kMaxTextureSize ||
        spec.height > kMaxTextureSize || channels <= 0) {
        if (error) *error += prefix + "unsupported size or channel count";
        return false;
    }
    const std::size_t texel_count = static_cast<std::size_t>(spec.width) * spec.height;
    std::vector<unsigned char> pixels(texel_count * channels);
    if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, pixels.data())) {
        if (error) *error += prefix + "decoding failed (" + input->geterror() + ")";
        return false;
    }
    image->width = spec.width;
    image->height = spec.height;
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image = to_rgba(pixels, channels, texel_count);
    return true;
}

}  // namespace bvhsim::scene
