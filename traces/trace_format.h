// The trace format's constants and fixed-size records (traces/FORMAT.md, version 1.0).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace bvhsim::traces {

inline constexpr char kMagic[8] = {'B', 'V', 'H', 'T', 'R', 'A', 'C', 'E'};
inline constexpr uint16_t kVersionMajor = 1;
inline constexpr uint16_t kVersionMinor = 0;
inline constexpr uint32_t kFlagEmbeddedImage = 1u;
inline constexpr size_t kHeaderBytes = 64;
inline constexpr size_t kBlockHeaderBytes = 48;
inline constexpr size_t kFooterBytes = 32;
inline constexpr uint32_t kMaxRaysPerBlock = 65536;
inline constexpr size_t kRayTypeBytes = 16;
/// Bytes of one ray's fixed records in a payload: ray, counters, hit.
inline constexpr size_t kRayRecordBytes = 48 + 32 + 32;

/// A trace that cannot be read: truncated, corrupted, wrong version or mismatched.
struct TraceError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct TraceHeader {
    uint16_t version_major = kVersionMajor;
    uint16_t version_minor = kVersionMinor;
    uint32_t flags = 0;
    uint64_t fingerprint = 0;
    uint64_t image_words = 0;
    uint32_t settings_bytes = 0;
    uint32_t tsharp[4] = {};
    uint32_t model_options = 0;
    uint32_t stack_limit = 0;
};

struct TraceTotals {
    uint32_t blocks = 0;
    uint64_t rays = 0;
    uint64_t instructions = 0;
    uint32_t block_crc = 0;  // crc32 over the block crcs
};

uint32_t crc32_of(const void* data, size_t bytes, uint32_t crc = 0);

}  // namespace bvhsim::traces
