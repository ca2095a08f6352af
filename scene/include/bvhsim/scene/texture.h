// texture.h: a decoded texture image, 8-bit RGBA, and how shaders sample it.
//
// glTF stores base colour and emissive textures sRGB-encoded (glTF 2.0 spec §3.9.2, §3.9.4);
// sample() returns linear values for such textures. Wrapping is REPEAT, the glTF sampler
// default (spec §5.26).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace bvhsim::scene {

struct Texture {
    std::string name;
    int width = 0;
    int height = 0;
    bool srgb = true;                 ///< texels are sRGB-encoded colours
    std::vector<std::uint8_t> rgba8;  ///< width * height * 4 bytes, row 0 = top (v = 0)

    bool empty() const { return width <= 0 || height <= 0; }
    /// The texel at integer coordinates (wrapped), in [0, 1], linearised when srgb.
    glm::vec4 texel(int x, int y) const;
    /// Bilinear sample at (u, v) with REPEAT wrapping; (0, 0) is the top-left corner.
    glm::vec4 sample(glm::vec2 uv) const;
};

/// The sRGB transfer function, inverse (IEC 61966-2-1).
float srgb_to_linear(float encoded);

}  // namespace bvhsim::scene
