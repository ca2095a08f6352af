// reference_cache.h: converged reference images cached on disk under a content key, so studies
// and reruns render each reference once. A cached file carries its own size and a checksum of
// its pixels; a file that is truncated, corrupt or of another size is never used (the caller
// renders it again). Writes go to FILE.partial and are renamed into place.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "bvhsim/render/image.h"

namespace bvhsim::render {

/// 32 lower-case hex digits: two 64-bit fingerprints of `canonical_text` (the settings that
/// change the image, written in a fixed order by the caller).
std::string reference_key(const std::string& canonical_text);

/// Where the reference of `key` lives in `cache_dir` (KEY.ref; KEY.json beside it holds the
/// canonical text, for people).
std::filesystem::path reference_file(const std::filesystem::path& cache_dir,
                                     const std::string& key);

/// The cached image when `file` exists, is complete, its checksum matches and it is
/// width x height; nullopt otherwise (also when it cannot be read).
std::optional<Image> load_reference(const std::filesystem::path& file, int width, int height);

/// Writes `image` (float32 RGB, bit-exact) and the canonical text beside it, each through a
/// .partial file and a rename. Throws std::runtime_error with one line when it cannot write.
void store_reference(const std::filesystem::path& file, const Image& image,
                     const std::string& canonical_text);

}  // namespace bvhsim::render
