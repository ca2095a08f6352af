// gltf_image_loader.h: decodes glTF images through OpenImageIO (docs/architecture.md §6).
//
// Registered with tinygltf::TinyGLTF::SetImageLoader, so tinygltf never uses its built-in
// stb_image path. Every image becomes 8-bit RGBA. Real files hold images that OpenImageIO
// cannot read from memory (readers without I/O proxy support, such as SGI .rgb): an external
// image is then decoded from its file. An image that still cannot be decoded (or a missing
// file) is left empty and counted, so that its materials fall back to their factors and the
// loader warns once.
#pragma once

#include <filesystem>
#include <string>

namespace tinygltf {
struct Image;
}

namespace bvhsim::scene {

/// Largest width or height accepted; larger images are rejected as malformed.
inline constexpr int kMaxTextureSize = 16384;

/// The loader's user data: where external images live, and what could not be decoded.
struct ImageLoadContext {
    std::filesystem::path base_dir;  ///< the glTF file's folder
    int undecoded = 0;               ///< images left empty
    std::string first_problem;       ///< why the first of them was
};

/// tinygltf's LoadImageDataFunction signature. `user_data`: an ImageLoadContext, or null.
/// With a context, an image that cannot be decoded is left empty (width 0) and counted, and
/// true is returned; without one, false is returned with *error set.
bool load_image_with_oiio(tinygltf::Image* image, int image_index, std::string* error,
                          std::string* warning, int required_width, int required_height,
                          const unsigned char* bytes, int size, void* user_data);

}  // namespace bvhsim::scene
