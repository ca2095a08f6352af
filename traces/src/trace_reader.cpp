#include "bvhsim/traces/trace_reader.h"

#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "bvhsim/traces/byte_codec.h"

namespace bvhsim::traces {
namespace {

std::vector<uint8_t> decompress(const std::vector<uint8_t>& stored, size_t raw_size,
                                const std::string& part) {
    std::vector<uint8_t> raw(raw_size);
    uLongf size = raw_size;
    if (::uncompress(raw.data(), &size, stored.data(), stored.size()) != Z_OK || size != raw_size)
        throw TraceError(part + ": the compressed payload does not decode to its stated size");
    return raw;
}

uint32_t le32(const uint8_t* p) {
    return p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<uint32_t>(p[3]) << 24);
}

// Sanity limits: a corrupted size field must not make the reader allocate gigabytes.
constexpr uint64_t kMaxSettingsBytes = 1u << 24;
constexpr uint64_t kMaxImageWords = 1ull << 32;

}  // namespace

TraceReader::TraceReader(const std::string& path) : m_path(path) {
    std::error_code error;
    m_file_bytes = std::filesystem::file_size(path, error);
    if (error) throw TraceError("cannot read '" + path + "': " + error.message());
    m_file = std::fopen(path.c_str(), "rb");
    if (!m_file) throw TraceError("cannot open '" + path + "': " + std::strerror(errno));
    try {
        read_header();
    } catch (...) {  // no destructor runs for a constructor that throws: close the file here
        std::fclose(m_file);
        m_file = nullptr;
        throw;
    }
}

TraceReader::~TraceReader() {
    if (m_file) std::fclose(m_file);
}

void TraceReader::fail(const std::string& what) const {
    throw TraceError(m_path + ": " + what + " (at byte " + std::to_string(m_offset) + ")");
}

std::vector<uint8_t> TraceReader::read_exactly(size_t size, const char* part) {
    if (size > m_file_bytes - std::min(m_offset, m_file_bytes))
        fail(std::string("truncated in the ") + part);
    std::vector<uint8_t> bytes(size);
    if (std::fread(bytes.data(), 1, size, m_file) != size)
        fail(std::string("truncated in the ") + part);
    m_offset += size;
    return bytes;
}

void TraceReader::read_header() {
    const auto bytes = read_exactly(kHeaderBytes, "header");
    if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
        fail("not a bvhsim trace (bad magic)");
    ByteReader in(bytes.data() + 8, kHeaderBytes - 8, "header");
    m_header.version_major = in.get<uint16_t>();
    m_header.version_minor = in.get<uint16_t>();
    const bool readable =
        (m_header.version_major == kVersionMajor && m_header.version_minor <= kVersionMinor) ||
        (m_header.version_major >= kOldestReadableMajor && m_header.version_major < kVersionMajor);
    if (!readable)
        fail("trace version " + std::to_string(m_header.version_major) + "." +
             std::to_string(m_header.version_minor) + " is not readable by this bvhsim (reads " +
             std::to_string(kOldestReadableMajor) + ".x to " + std::to_string(kVersionMajor) + "." +
             std::to_string(kVersionMinor) + ")");
    m_header.flags = in.get<uint32_t>();
    m_header.fingerprint = in.get<uint64_t>();
    m_header.image_words = in.get<uint64_t>();
    m_header.settings_bytes = in.get<uint32_t>();
    for (uint32_t& word : m_header.tsharp) word = in.get<uint32_t>();
    m_header.model_options = in.get<uint32_t>();
    m_header.stack_limit = in.get<uint32_t>();
    if (in.get<uint32_t>() != crc32_of(bytes.data(), kHeaderBytes - 4))
        fail("header checksum mismatch (corrupted)");
    if (m_header.settings_bytes > kMaxSettingsBytes || m_header.image_words > kMaxImageWords)
        fail("implausible header sizes");

    const auto settings = read_exactly(m_header.settings_bytes + 4u, "settings");
    if (le32(settings.data() + m_header.settings_bytes) !=
        crc32_of(settings.data(), m_header.settings_bytes))
        fail("settings checksum mismatch (corrupted)");
    try {
        m_settings =
            nlohmann::json::parse(settings.begin(), settings.begin() + m_header.settings_bytes);
    } catch (const nlohmann::json::exception&) {
        fail("settings are not valid JSON");
    }
    if (!(m_header.flags & kFlagEmbeddedImage)) return;
    const auto size_bytes = read_exactly(4, "image");
    const auto stored = read_exactly(le32(size_bytes.data()), "image");
    const auto crc = read_exactly(4, "image");
    if (le32(crc.data()) != crc32_of(stored.data(), stored.size()))
        fail("image checksum mismatch (corrupted)");
    const auto raw = decompress(stored, m_header.image_words * 4, m_path + ": image");
    m_image.emplace(m_header.image_words);
    std::memcpy(m_image->data(), raw.data(), raw.size());
}

void TraceReader::decode_payload(const std::vector<uint8_t>& raw, uint32_t rays,
                                 uint32_t instructions, uint32_t range_reads, TraceBlock& block) {
    ByteReader in(raw.data(), raw.size(), m_path + ": block " + std::to_string(m_running.blocks));
    block.rays.resize(rays);
    block.counters.resize(rays);
    block.hits.resize(rays);
    in.get_bytes(block.rays.data(), rays * sizeof(BvhTraversalRay));
    in.get_bytes(block.counters.data(), rays * sizeof(BvhRayCounters));
    in.get_bytes(block.hits.data(), rays * sizeof(BvhTraversalHit));
    block.stream_offsets.assign(rays + 1, 0);
    for (uint32_t i = 0; i < rays; ++i)
        block.stream_offsets[i + 1] = block.stream_offsets[i] + block.counters[i].iterations;
    if (block.stream_offsets.back() != instructions)
        fail("the counters disagree with the block's instruction count");
    block.stream_pointers.resize(instructions);
    for (uint32_t i = 0; i < rays; ++i) {
        uint32_t previous = 0;
        for (uint64_t k = block.stream_offsets[i]; k < block.stream_offsets[i + 1]; ++k)
            previous = block.stream_pointers[k] = in.get_delta(previous);
    }
    block.range_reads.resize(range_reads);
    for (uint32_t i = 0; i < range_reads; ++i) {
        RangeRead& read = block.range_reads[i];
        read.ray = in.get<uint32_t>();
        read.pointer = in.get<uint32_t>();
        if (read.ray >= rays || (i > 0 && read.ray <= block.range_reads[i - 1].ray))
            fail("a range read names no ray of its block, or is out of order (corrupted)");
    }
    if (in.remaining() != 0) fail("a block payload has trailing bytes");
}

bool TraceReader::next(TraceBlock& block) {
    if (m_finished) return false;
    const auto tag = read_exactly(4, "block tag");
    if (std::memcmp(tag.data(), "END1", 4) == 0) {
        read_footer(tag);
        return false;
    }
    const bool v1 = m_header.version_major == 1;
    if (std::memcmp(tag.data(), v1 ? "BLK1" : "BLK2", 4) != 0)
        fail("expected a block or the footer (corrupted)");
    const size_t header_bytes = v1 ? kBlockHeaderBytesV1 : kBlockHeaderBytes;
    const auto rest = read_exactly(header_bytes - 4, "block header");
    std::vector<uint8_t> header(tag);
    header.insert(header.end(), rest.begin(), rest.end());
    ByteReader in(header.data() + 4, header.size() - 4, "block header");
    block.batch = in.get<uint32_t>();
    block.dispatch = v1 ? 0 : in.get<uint32_t>();
    block.bounce = in.get<uint32_t>();
    const uint32_t rays = in.get<uint32_t>(), instructions = in.get<uint32_t>();
    char type[kRayTypeBytes + 1] = {};
    in.get_bytes(type, kRayTypeBytes);
    block.ray_type = type;
    const uint32_t range_reads = v1 ? 0 : in.get<uint32_t>();
    const uint32_t raw_size = in.get<uint32_t>(), stored_size = in.get<uint32_t>();
    if (in.get<uint32_t>() != crc32_of(header.data(), header_bytes - 4))
        fail("block header checksum mismatch (corrupted)");
    if (v1) {  // a dispatch per run of one ray type and bounce, as the writer numbers them
        if (m_v1_dispatches == 0 || block.ray_type != m_v1_last_type ||
            block.bounce != m_v1_last_bounce) {
            ++m_v1_dispatches;
            m_v1_last_type = block.ray_type;
            m_v1_last_bounce = block.bounce;
        }
        block.dispatch = m_v1_dispatches - 1;
    }
    // Bounds that a corrupted header cannot pass: each pointer takes at least one byte, and
    // deflate expands at most 1032:1 (zlib's technical details).
    const uint64_t fixed = static_cast<uint64_t>(rays) * kRayRecordBytes +
                           static_cast<uint64_t>(range_reads) * kRangeReadBytes;
    if (rays > kMaxRaysPerBlock || range_reads > rays || raw_size < fixed ||
        instructions > raw_size - fixed || raw_size > 1032ull * stored_size + 64)
        fail("implausible block sizes (corrupted)");
    const auto stored = read_exactly(stored_size, "block payload");
    const auto crc = read_exactly(4, "block payload");
    const uint32_t stored_crc = le32(crc.data());
    if (stored_crc != crc32_of(stored.data(), stored.size()))
        fail("block payload checksum mismatch (corrupted)");
    decode_payload(decompress(stored, raw_size, m_path + ": block"), rays, instructions,
                   range_reads, block);
    block.stored_bytes = header_bytes + stored_size + 4;
    m_running.block_crc = crc32_of(crc.data(), 4, m_running.block_crc);
    m_running.blocks += 1;
    m_running.rays += rays;
    m_running.instructions += instructions;
    return true;
}

void TraceReader::read_footer(const std::vector<uint8_t>& tag) {
    const auto rest = read_exactly(kFooterBytes - 4, "footer");
    std::vector<uint8_t> footer(tag);
    footer.insert(footer.end(), rest.begin(), rest.end());
    ByteReader in(footer.data() + 4, footer.size() - 4, "footer");
    m_totals.blocks = in.get<uint32_t>();
    m_totals.rays = in.get<uint64_t>();
    m_totals.instructions = in.get<uint64_t>();
    m_totals.block_crc = in.get<uint32_t>();
    if (in.get<uint32_t>() != crc32_of(footer.data(), kFooterBytes - 4))
        fail("footer checksum mismatch (corrupted)");
    if (m_totals.blocks != m_running.blocks || m_totals.rays != m_running.rays ||
        m_totals.instructions != m_running.instructions ||
        m_totals.block_crc != m_running.block_crc)
        fail("the footer disagrees with the blocks read (blocks missing or reordered)");
    if (m_offset != m_file_bytes) fail("bytes after the footer");
    m_finished = true;
}

}  // namespace bvhsim::traces
