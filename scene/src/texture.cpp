// texture.cpp: texel fetch and bilinear sampling (see texture.h).
#include "bvhsim/scene/texture.h"

#include <cmath>

namespace bvhsim::scene {

float srgb_to_linear(float encoded) {
    // IEC 61966-2-1, the piecewise sRGB decoding curve.
    return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

namespace {

int wrap(int coordinate, int size) {
    const int r = coordinate % size;
    return r < 0 ? r + size : r;
}

}  // namespace

glm::vec4 Texture::texel(int x, int y) const {
    if (empty()) return glm::vec4(1.0f);
    const std::size_t index =
        (static_cast<std::size_t>(wrap(y, height)) * width + wrap(x, width)) * 4;
    glm::vec4 value(rgba8[index], rgba8[index + 1], rgba8[index + 2], rgba8[index + 3]);
    value /= 255.0f;
    if (srgb) {
        value.x = srgb_to_linear(value.x);
        value.y = srgb_to_linear(value.y);
        value.z = srgb_to_linear(value.z);
    }
    return value;
}

glm::vec4 Texture::sample(glm::vec2 uv) const {
    if (empty()) return glm::vec4(1.0f);
    // Texel centres sit at (i + 0.5) / size (glTF follows the OpenGL convention).
    const float x = uv.x * static_cast<float>(width) - 0.5f;
    const float y = uv.y * static_cast<float>(height) - 0.5f;
    if (!std::isfinite(x) || !std::isfinite(y)) return texel(0, 0);
    const float fx = std::floor(x), fy = std::floor(y);
    // Reduce far-away coordinates first so the int conversion cannot overflow.
    const int x0 = static_cast<int>(std::fmod(fx, static_cast<float>(width)));
    const int y0 = static_cast<int>(std::fmod(fy, static_cast<float>(height)));
    const float tx = x - fx, ty = y - fy;
    const glm::vec4 top = glm::mix(texel(x0, y0), texel(x0 + 1, y0), tx);
    const glm::vec4 bottom = glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), tx);
    return glm::mix(top, bottom, ty);
}

}  // namespace bvhsim::scene
