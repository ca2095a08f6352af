// procedural_textures.cpp: see procedural_textures.h. Colours are given linear and stored
// sRGB-encoded, as glTF base colour textures are (spec §3.9.2).
#include "procedural_textures.h"

#include <algorithm>
#include <cmath>

#include "bvhsim/scene/random.h"

namespace bvhsim::scene {

namespace {

std::uint8_t encode_srgb(float linear) {
    const float c = std::clamp(linear, 0.0f, 1.0f);
    const float encoded = c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
    return static_cast<std::uint8_t>(std::lround(encoded * 255.0f));
}

/// Fills a size x size texture from texel(u, v) -> linear colour, u, v in [0, 1).
template <typename Texel>
Texture make_texture(const char* name, int size, Texel&& texel) {
    Texture texture;
    texture.name = name;
    texture.width = texture.height = size;
    texture.rgba8.resize(static_cast<std::size_t>(size) * size * 4);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const glm::vec3 c = texel((static_cast<float>(x) + 0.5f) / static_cast<float>(size),
                                      (static_cast<float>(y) + 0.5f) / static_cast<float>(size));
            std::uint8_t* out = &texture.rgba8[(static_cast<std::size_t>(y) * size + x) * 4];
            out[0] = encode_srgb(c.x);
            out[1] = encode_srgb(c.y);
            out[2] = encode_srgb(c.z);
            out[3] = 255;
        }
    }
    return texture;
}

/// Smooth value noise on an integer lattice with `cells` cells per unit.
float value_noise(float u, float v, float cells, std::uint32_t seed) {
    const float x = u * cells, y = v * cells;
    const float fx = std::floor(x), fy = std::floor(y);
    const auto ix = static_cast<std::uint32_t>(static_cast<int>(fx) & 1023);
    const auto iy = static_cast<std::uint32_t>(static_cast<int>(fy) & 1023);
    const float tx = x - fx, ty = y - fy;
    const float sx = tx * tx * (3.0f - 2.0f * tx), sy = ty * ty * (3.0f - 2.0f * ty);
    const float a = hash_to_unit(ix, iy, seed), b = hash_to_unit(ix + 1, iy, seed);
    const float c = hash_to_unit(ix, iy + 1, seed), d = hash_to_unit(ix + 1, iy + 1, seed);
    return (a + (b - a) * sx) + ((c + (d - c) * sx) - (a + (b - a) * sx)) * sy;
}

}  // namespace

Texture checker_texture(int size, int squares, glm::vec3 color_a, glm::vec3 color_b) {
    return make_texture("checker", size, [&](float u, float v) {
        const int cu = static_cast<int>(u * static_cast<float>(squares));
        const int cv = static_cast<int>(v * static_cast<float>(squares));
        return ((cu + cv) & 1) ? color_b : color_a;
    });
}

Texture wood_texture(int size, glm::vec3 light, glm::vec3 dark, int planks) {
    return make_texture("wood", size, [&](float u, float v) {
        const float plank = std::floor(v * static_cast<float>(planks));
        const float seam =
            std::fabs(v * static_cast<float>(planks) - plank - 0.5f) > 0.47f ? 0.5f : 1.0f;
        const float warp = value_noise(u, v, 6.0f, 7u + static_cast<std::uint32_t>(plank)) * 3.0f;
        const float rings = 0.5f + 0.5f * std::sin((u * 40.0f + warp + plank * 1.7f) * 3.14159f);
        return glm::mix(dark, light, rings * rings) * seam;
    });
}

Texture brick_texture(int size, glm::vec3 brick, glm::vec3 mortar) {
    return make_texture("brick", size, [&](float u, float v) {
        const float rows = 16.0f, columns = 8.0f;
        const float row = std::floor(v * rows);
        const float shifted = u * columns + (static_cast<int>(row) & 1 ? 0.5f : 0.0f);
        const float fu = shifted - std::floor(shifted), fv = v * rows - row;
        if (fu < 0.05f || fv < 0.1f) return mortar;
        const float tint = 0.8f + 0.4f * hash_to_unit(static_cast<std::uint32_t>(shifted),
                                                      static_cast<std::uint32_t>(row), 3u);
        return brick * tint;
    });
}

Texture leaf_texture(int size) {
    return make_texture("leaf", size, [&](float u, float v) {
        const glm::vec3 base =
            glm::mix(glm::vec3(0.05f, 0.25f, 0.03f), glm::vec3(0.2f, 0.5f, 0.08f), v);
        const float distance = std::fabs(u - 0.5f);
        const float side = std::fabs(std::fmod(v * 10.0f + distance * 6.0f, 1.0f) - 0.5f);
        if (distance < 0.02f || side < 0.04f) return glm::vec3(0.35f, 0.55f, 0.2f);
        return base;
    });
}

Texture facade_texture(int size, int columns, int rows, glm::vec3 wall, glm::vec3 window) {
    return make_texture("facade", size, [&](float u, float v) {
        const float fu =
            u * static_cast<float>(columns) - std::floor(u * static_cast<float>(columns));
        const float fv = v * static_cast<float>(rows) - std::floor(v * static_cast<float>(rows));
        const bool glass = fu > 0.2f && fu < 0.8f && fv > 0.25f && fv < 0.8f;
        return glass ? window : wall;
    });
}

}  // namespace bvhsim::scene
