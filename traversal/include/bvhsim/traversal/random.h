// Counter-based random numbers: a value is a pure function of (seed, pixel, sample, bounce,
// dimension), so exact and LOD renders draw the same numbers for the same path vertex
// (docs/traversal.md §2-3) and nothing depends on thread scheduling. The mixer is PCG's
// output permutation on a 64-bit LCG step (O'Neill 2014), applied per key word.
#pragma once

#include <cstdint>

namespace bvhsim::traversal {

inline uint32_t pcg_hash(uint32_t value) {
    const uint32_t state = value * 747796405u + 2891336453u;
    const uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

struct RandomKey {
    uint32_t seed = 0, pixel = 0, sample = 0, bounce = 0;
};

/// A uniform float in [0, 1) with 24 random bits, for dimension `dimension` of `key`.
inline float random_float(const RandomKey& key, uint32_t dimension) {
    uint32_t h = pcg_hash(key.seed ^ 0x9e3779b9u);
    h = pcg_hash(h ^ key.pixel);
    h = pcg_hash(h ^ key.sample);
    h = pcg_hash(h ^ key.bounce);
    h = pcg_hash(h ^ dimension);
    return static_cast<float>(h >> 8) * 0x1p-24f;
}

}  // namespace bvhsim::traversal
