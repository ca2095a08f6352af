// image_codecs.h: reading and writing image files (PNG, OpenEXR, and what glTF embeds) through
// OpenImageIO, loaded only when an image is first read or written (docs/architecture.md §2).
//
// OpenImageIO brings about 260 shared libraries (video, DICOM, GIS codecs): loading them at
// start-up cost every bvhsim command about 0.2 s and 125 MB before its first line of work.
// The codecs therefore live in a module, <build or prefix>/lib/bvhsim/libbvhsim_openimageio.so,
// built with the executables; commands that touch no image file never load it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace bvhsim::image_codecs {

/// A pixel component's type, in memory or in a file.
enum class PixelType { kUint8, kHalf, kFloat };

/// Pixels of `channels` interleaved components per pixel, rows top to bottom.
template <typename T>
struct Pixels {
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<T> values;
};

/// What the file held, read as floats: 8-bit files give values in [0, 1] as stored (sRGB
/// encoded when the file is), `file_type` says which it was.
struct FloatFile {
    Pixels<float> pixels;
    PixelType file_type = PixelType::kFloat;
};

class ImageCodecs {
  public:
    virtual ~ImageCodecs() = default;

    /// Writes a 3-channel image of `memory_type` components as `file_type` (the format from
    /// the path's extension), tagged linear or sRGB, with no date, software or host name, so
    /// the file's bytes depend on the pixels only. Throws std::runtime_error with one line.
    virtual void write_rgb(const std::string& path, int width, int height, PixelType file_type,
                           PixelType memory_type, const void* pixels, bool linear) const = 0;

    /// The bytes write_rgb would write to a file named `name` (its extension picks the
    /// format), encoded in memory: the caller writes them with every write checked
    /// (OpenImageIO's PNG writer does not report a full disk). Throws std::runtime_error.
    virtual std::vector<unsigned char> encode_rgb(const std::string& name, int width, int height,
                                                  PixelType file_type, PixelType memory_type,
                                                  const void* pixels, bool linear) const = 0;

    /// Reads every channel of the file's first image. Throws std::runtime_error with one line.
    virtual FloatFile read_floats(const std::string& path) const = 0;

    /// Decodes an encoded image in memory as 8-bit pixels of at most 4 channels; `name_hint`
    /// (e.g. "image.png") picks the reader. Images wider or taller than `max_size` are refused.
    /// False with `problem` set (one line) when it cannot.
    virtual bool decode_uint8(const unsigned char* bytes, std::size_t size,
                              const std::string& name_hint, int max_size,
                              Pixels<unsigned char>& out, std::string& problem) const = 0;

    /// As decode_uint8, from a file (for readers that cannot read from memory).
    virtual bool decode_file_uint8(const std::string& path, int max_size,
                                   Pixels<unsigned char>& out, std::string& problem) const = 0;
};

/// The codecs, loading the module on first use (thread-safe). The module is looked for as
/// lib/bvhsim/libbvhsim_openimageio.so beside the running executable and in its ancestors,
/// nearest first (as the helper scripts are, render/script_locator.h), or at the path in the
/// environment variable BVHSIM_IMAGE_CODECS. Throws std::runtime_error when it is missing.
const ImageCodecs& image_codecs();

}  // namespace bvhsim::image_codecs
