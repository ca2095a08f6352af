#include "bvhsim/render/reference_cache.h"

#include "bvhsim/render/output_dir.h"

#include <array>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "bvhsim/scene/fingerprint.h"

namespace bvhsim::render {
namespace fs = std::filesystem;
namespace {

// File layout (little-endian host order; the cache is local to a machine):
//   8 bytes magic, u32 width, u32 height, u64 payload bytes, u64 payload fingerprint,
//   then width * height * 3 float32.
constexpr char kMagic[8] = {'B', 'V', 'H', 'R', 'E', 'F', '0', '1'};
constexpr size_t kHeaderBytes = 32;

uint64_t text_fingerprint(const std::string& text) {
    return scene::fingerprint64(std::as_bytes(std::span(text.data(), text.size())));
}

void write_atomically(const fs::path& file, const char* data, size_t bytes) {
    write_file_atomically(file, std::string_view(data, bytes), "reference cache file");
}

}  // namespace

std::string reference_key(const std::string& canonical_text) {
    return scene::fingerprint_hex(text_fingerprint(canonical_text)) +
           scene::fingerprint_hex(text_fingerprint("bvhsim reference\n" + canonical_text));
}

fs::path reference_file(const fs::path& cache_dir, const std::string& key) {
    return cache_dir / (key + ".ref");
}

std::optional<Image> load_reference(const fs::path& file, int width, int height) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::nullopt;
    std::array<char, kHeaderBytes> header{};
    if (!in.read(header.data(), header.size())) return std::nullopt;
    if (std::memcmp(header.data(), kMagic, sizeof kMagic) != 0) return std::nullopt;
    uint32_t w = 0, h = 0;
    uint64_t bytes = 0, checksum = 0;
    std::memcpy(&w, header.data() + 8, 4);
    std::memcpy(&h, header.data() + 12, 4);
    std::memcpy(&bytes, header.data() + 16, 8);
    std::memcpy(&checksum, header.data() + 24, 8);
    if (static_cast<int>(w) != width || static_cast<int>(h) != height) return std::nullopt;
    Image image(width, height);
    if (bytes != image.size() * sizeof(glm::vec3)) return std::nullopt;
    if (!in.read(reinterpret_cast<char*>(image.pixels.data()), static_cast<std::streamsize>(bytes)))
        return std::nullopt;
    if (in.peek() != std::char_traits<char>::eof()) return std::nullopt;  // longer than stated
    if (scene::fingerprint_of(std::span(image.pixels)) != checksum) return std::nullopt;
    return image;
}

void store_reference(const fs::path& file, const Image& image, const std::string& canonical_text) {
    std::error_code error;
    fs::create_directories(file.parent_path(), error);
    if (error)
        throw std::runtime_error("cannot create the reference cache " +
                                 file.parent_path().string());
    const auto w = static_cast<uint32_t>(image.width), h = static_cast<uint32_t>(image.height);
    const uint64_t bytes = image.size() * sizeof(glm::vec3);
    const uint64_t checksum = scene::fingerprint_of(std::span(image.pixels));
    std::vector<char> data(kHeaderBytes + bytes);
    std::memcpy(data.data(), kMagic, sizeof kMagic);
    std::memcpy(data.data() + 8, &w, 4);
    std::memcpy(data.data() + 12, &h, 4);
    std::memcpy(data.data() + 16, &bytes, 8);
    std::memcpy(data.data() + 24, &checksum, 8);
    std::memcpy(data.data() + kHeaderBytes, image.pixels.data(), bytes);
    fs::path text_file = file;
    text_file.replace_extension(".json");
    write_atomically(text_file, canonical_text.data(), canonical_text.size());
    write_atomically(file, data.data(), data.size());
}

}  // namespace bvhsim::render
