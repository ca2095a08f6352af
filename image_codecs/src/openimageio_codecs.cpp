// openimageio_codecs.cpp: the codec module, ImageCodecs on OpenImageIO (see image_codecs.h).
// Built as a shared module that only the loader opens, so nothing else links OpenImageIO.
#include <algorithm>
#include <stdexcept>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "codec_module.h"

namespace bvhsim::image_codecs {
namespace {

OIIO::TypeDesc type_desc(PixelType type) {
    switch (type) {
        case PixelType::kUint8:
            return OIIO::TypeDesc::UINT8;
        case PixelType::kHalf:
            return OIIO::TypeDesc::HALF;
        case PixelType::kFloat:
            return OIIO::TypeDesc::FLOAT;
    }
    return OIIO::TypeDesc::UNKNOWN;
}

std::string one_line(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r') c = ' ';
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text;
}

/// Reads an opened image as 8-bit pixels of at most 4 channels; false with `problem` set.
bool read_uint8(OIIO::ImageInput& input, int max_size, Pixels<unsigned char>& out,
                std::string& problem) {
    const OIIO::ImageSpec& spec = input.spec();
    const int channels = std::min(spec.nchannels, 4);
    if (spec.width <= 0 || spec.height <= 0 || spec.width > max_size || spec.height > max_size ||
        channels <= 0) {
        problem = "unsupported size or channel count";
        return false;
    }
    out.width = spec.width;
    out.height = spec.height;
    out.channels = channels;
    out.values.resize(static_cast<std::size_t>(spec.width) * spec.height * channels);
    if (!input.read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, out.values.data())) {
        problem = "decoding failed (" + one_line(input.geterror()) + ")";
        return false;
    }
    return true;
}

OIIO::ImageSpec rgb_spec(int width, int height, PixelType file_type, bool linear) {
    OIIO::ImageSpec spec(width, height, 3, type_desc(file_type));
    spec.attribute("oiio:ColorSpace", linear ? "Linear" : "sRGB");
    // Byte-reproducible files: OpenImageIO's OpenEXR writer stamps the current time
    // (capDate) unless DateTime is given, so it is given empty.
    spec.attribute("DateTime", "");
    return spec;
}

class OpenImageIoCodecs final : public ImageCodecs {
  public:
    void write_rgb(const std::string& path, int width, int height, PixelType file_type,
                   PixelType memory_type, const void* pixels, bool linear) const override {
        auto out = OIIO::ImageOutput::create(path);
        if (!out) throw std::runtime_error("cannot write " + path + ": " + OIIO::geterror());
        const OIIO::ImageSpec spec = rgb_spec(width, height, file_type, linear);
        if (!out->open(path, spec) || !out->write_image(type_desc(memory_type), pixels) ||
            !out->close())
            throw std::runtime_error("cannot write " + path + ": " + one_line(out->geterror()));
    }

    std::vector<unsigned char> encode_rgb(const std::string& name, int width, int height,
                                          PixelType file_type, PixelType memory_type,
                                          const void* pixels, bool linear) const override {
        auto out = OIIO::ImageOutput::create(name);
        if (!out || !out->supports("ioproxy"))
            throw std::runtime_error("cannot encode " + name + ": no in-memory writer for it");
        std::vector<unsigned char> bytes;
        OIIO::Filesystem::IOVecOutput memory(bytes);
        out->set_ioproxy(&memory);
        const OIIO::ImageSpec spec = rgb_spec(width, height, file_type, linear);
        if (!out->open(name, spec) || !out->write_image(type_desc(memory_type), pixels) ||
            !out->close())
            throw std::runtime_error("cannot encode " + name + ": " + one_line(out->geterror()));
        return bytes;
    }

    FloatFile read_floats(const std::string& path) const override {
        auto in = OIIO::ImageInput::open(path);
        if (!in) throw std::runtime_error("cannot read " + path + ": " + OIIO::geterror());
        const OIIO::ImageSpec& spec = in->spec();
        FloatFile file;
        file.file_type = spec.format == OIIO::TypeDesc::UINT8  ? PixelType::kUint8
                         : spec.format == OIIO::TypeDesc::HALF ? PixelType::kHalf
                                                               : PixelType::kFloat;
        file.pixels.width = spec.width;
        file.pixels.height = spec.height;
        file.pixels.channels = spec.nchannels;
        file.pixels.values.resize(static_cast<std::size_t>(spec.width) * spec.height *
                                  spec.nchannels);
        if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT,
                            file.pixels.values.data()))
            throw std::runtime_error("cannot read " + path + ": " + in->geterror());
        return file;
    }

    bool decode_uint8(const unsigned char* bytes, std::size_t size, const std::string& name_hint,
                      int max_size, Pixels<unsigned char>& out,
                      std::string& problem) const override {
        OIIO::Filesystem::IOMemReader reader(bytes, size);
        auto input = OIIO::ImageInput::open(name_hint, nullptr, &reader);
        if (!input) {
            problem = "OpenImageIO cannot decode it (" + one_line(OIIO::geterror()) + ")";
            return false;
        }
        return read_uint8(*input, max_size, out, problem);
    }

    bool decode_file_uint8(const std::string& path, int max_size, Pixels<unsigned char>& out,
                           std::string& problem) const override {
        auto input = OIIO::ImageInput::open(path);
        if (!input) {
            problem = "OpenImageIO cannot open it (" + one_line(OIIO::geterror()) + ")";
            return false;
        }
        return read_uint8(*input, max_size, out, problem);
    }
};

}  // namespace
}  // namespace bvhsim::image_codecs

extern "C" const bvhsim::image_codecs::ImageCodecs* BVHSIM_IMAGE_CODECS_ENTRY() {
    static const bvhsim::image_codecs::OpenImageIoCodecs codecs;
    return &codecs;
}
