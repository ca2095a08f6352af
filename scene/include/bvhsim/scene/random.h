// random.h: a tiny deterministic generator for the built-in scenes (SplitMix64, Steele, Lea
// and Flood, "Fast splittable pseudorandom number generators", OOPSLA 2014). Same sequence on
// every platform, so a built-in scene has the same bits on every run.
#pragma once

#include <cstdint>

namespace bvhsim::scene {

class SplitMix64 {
  public:
    explicit SplitMix64(std::uint64_t seed) : m_state(seed) {}

    std::uint64_t next() {
        std::uint64_t z = (m_state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    /// Uniform in [0, 1), 24 random bits (exact in fp32).
    float uniform() { return static_cast<float>(next() >> 40) * 0x1.0p-24f; }
    /// Uniform in [lo, hi).
    float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }

  private:
    std::uint64_t m_state;
};

/// A hash of two integers to [0, 1) (for value noise in procedural textures).
inline float hash_to_unit(std::uint32_t x, std::uint32_t y, std::uint32_t seed) {
    SplitMix64 mix((static_cast<std::uint64_t>(x) << 32 | y) ^
                   (static_cast<std::uint64_t>(seed) << 17));
    return mix.uniform();
}

}  // namespace bvhsim::scene
