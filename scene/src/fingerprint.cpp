// fingerprint.cpp: see fingerprint.h.
#include "bvhsim/scene/fingerprint.h"

#include <cstdio>

#include <OpenImageIO/hash.h>

namespace bvhsim::scene {

std::uint64_t fingerprint64(std::span<const std::byte> bytes) {
    return OIIO::farmhash::Fingerprint64(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

std::uint64_t combine_fingerprints(std::span<const std::uint64_t> parts) {
    return fingerprint_of(parts);
}

std::string fingerprint_hex(std::uint64_t fingerprint) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(fingerprint));
    return text;
}

}  // namespace bvhsim::scene
