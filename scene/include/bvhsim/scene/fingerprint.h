// fingerprint.h: the 64-bit hash used for determinism checks and trace headers.
//
// OpenImageIO's farmhash Fingerprint64 (Google FarmHash, fingerprint variant: the same value
// on every platform and release), so a fingerprint printed today matches one printed later.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace bvhsim::scene {

/// Fingerprint64 of the bytes.
std::uint64_t fingerprint64(std::span<const std::byte> bytes);

/// Fingerprint of a contiguous array of trivially copyable values.
template <typename T, std::size_t Extent>
std::uint64_t fingerprint_of(std::span<T, Extent> values) {
    return fingerprint64(std::as_bytes(values));
}

/// Combines fingerprints in order (the fingerprint of their concatenated bytes).
std::uint64_t combine_fingerprints(std::span<const std::uint64_t> parts);

/// 16 lower-case hex digits.
std::string fingerprint_hex(std::uint64_t fingerprint);

}  // namespace bvhsim::scene
