// The trace format's constants and fixed-size records (traces/FORMAT.md, version 2.0).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace bvhsim::traces {

inline constexpr char kMagic[8] = {'B', 'V', 'H', 'T', 'R', 'A', 'C', 'E'};
inline constexpr uint16_t kVersionMajor = 2;
/// The oldest major version a reader still reads (1.x: no dispatch index, no range reads).
inline constexpr uint16_t kOldestReadableMajor = 1;
inline constexpr uint16_t kVersionMinor = 0;
inline constexpr uint32_t kFlagEmbeddedImage = 1u;
inline constexpr size_t kHeaderBytes = 64;
inline constexpr size_t kBlockHeaderBytes = 56;  // 48 in version 1
inline constexpr size_t kBlockHeaderBytesV1 = 48;
/// Bytes of one range read in a payload: ray index in the block, node pointer.
inline constexpr size_t kRangeReadBytes = 8;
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

/// A proxy hit's triangle-range read: ray `ray` of its block read the 64 B at `pointer` (a
/// node pointer of type timing::kRangeReadType, 7) after its traversal.
struct RangeRead {
    uint32_t ray = 0;
    uint32_t pointer = 0;
    bool operator==(const RangeRead&) const = default;
};

struct TraceTotals {
    uint32_t blocks = 0;
    uint64_t rays = 0;
    uint64_t instructions = 0;
    uint32_t block_crc = 0;  // crc32 over the block crcs
};

uint32_t crc32_of(const void* data, size_t bytes, uint32_t crc = 0);

}  // namespace bvhsim::traces
