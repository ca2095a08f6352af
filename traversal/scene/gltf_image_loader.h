// gltf_image_loader.h: decodes glTF images through OpenImageIO (shared/DESIGN.md §11).
//
// Registered with tinygltf::TinyGLTF::SetImageLoader, so tinygltf never uses its built-in
// stb_image path. Every image becomes 8-bit RGBA.
#pragma once

#include <string>

namespace tinygltf {
struct Image;
}

namespace bvhsim::scene {

/// Largest width or height accepted; larger images are rejected as malformed.
inline constexpr int kMaxTextureSize = 16384;

/// tinygltf's LoadImageDataFunction signature. Returns false and sets *error when the bytes
/// are not an image OpenImageIO can read.
bool load_image_with_oiio(tinygltf::Image* image, int image_index, std::string* error,
                          std::string* warning, int required_width, int required_height,
                          const unsigned char* bytes, int size, void* user_data);

}  // namespace bvhsim::scene
