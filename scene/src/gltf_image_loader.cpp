// gltf_image_loader.cpp: the image codecs as tinygltf's image decoder (see gltf_image_loader.h).
#include "gltf_image_loader.h"

#include <cctype>
#include <cstring>
#include <vector>

#include <tiny_gltf.h>

#include "bvhsim/image_codecs/image_codecs.h"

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

/// The decoded pixels as tinygltf's 8-bit RGBA image.
void store_rgba(const image_codecs::Pixels<unsigned char>& pixels, tinygltf::Image& image) {
    image.width = pixels.width;
    image.height = pixels.height;
    image.component = 4;
    image.bits = 8;
    image.pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image.image = to_rgba(pixels.values, pixels.channels,
                          static_cast<std::size_t>(pixels.width) * pixels.height);
}

bool decode_bytes(tinygltf::Image& image, const unsigned char* bytes, int size,
                  std::string& problem) {
    image_codecs::Pixels<unsigned char> pixels;
    if (!image_codecs::image_codecs().decode_uint8(bytes, static_cast<std::size_t>(size),
                                                   pseudo_file_name(image, bytes, size),
                                                   kMaxTextureSize, pixels, problem))
        return false;
    store_rgba(pixels, image);
    return true;
}

/// URIs are percent-encoded (RFC 3986 §2.1; glTF 2.0 spec §2.8 "URIs").
std::string percent_decoded(const std::string& uri) {
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(uri[i + 1]) &&
            std::isxdigit(uri[i + 2])) {
            out += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

/// An external image straight from its file: OpenImageIO's readers without I/O proxy
/// support can still read a file by name.
bool decode_file(tinygltf::Image& image, const std::filesystem::path& base_dir) {
    if (image.uri.empty() || image.uri.rfind("data:", 0) == 0) return false;
    const std::filesystem::path file = base_dir / percent_decoded(image.uri);
    image_codecs::Pixels<unsigned char> pixels;
    std::string problem;
    if (!image_codecs::image_codecs().decode_file_uint8(file.string(), kMaxTextureSize, pixels,
                                                        problem))
        return false;
    store_rgba(pixels, image);
    return true;
}

}  // namespace

bool load_image_with_oiio(tinygltf::Image* image, int image_index, std::string* error,
                          std::string* /*warning*/, int /*required_width*/, int /*required_height*/,
                          const unsigned char* bytes, int size, void* user_data) {
    auto* context = static_cast<ImageLoadContext*>(user_data);
    std::string problem = "no image data";
    if (bytes != nullptr && size > 0 && decode_bytes(*image, bytes, size, problem)) return true;
    if (context && decode_file(*image, context->base_dir)) return true;
    const std::string message = "image " + std::to_string(image_index) + ": " + problem;
    if (!context) {
        if (error) *error += message;
        return false;
    }
    image->width = image->height = 0;
    image->image.clear();
    if (context->undecoded++ == 0) context->first_problem = message;
    return true;
}

}  // namespace bvhsim::scene
