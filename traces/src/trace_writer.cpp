#include "bvhsim/traces/trace_writer.h"

#include <zlib.h>

#include <cstring>

#include "bvhsim/bvh/bvh_image.h"
#include "bvhsim/stats/output_file.h"
#include "bvhsim/traces/byte_codec.h"

namespace bvhsim::traces {
namespace {

std::vector<uint8_t> compress(const std::vector<uint8_t>& raw) {
    uLongf size = compressBound(raw.size());
    std::vector<uint8_t> stored(size);
    if (::compress2(stored.data(), &size, raw.data(), raw.size(), Z_BEST_SPEED) != Z_OK)
        throw TraceError("zlib could not compress a trace block");
    stored.resize(size);
    return stored;
}

std::vector<uint8_t> header_bytes(const TraceSettings& settings, uint32_t settings_size) {
    ByteWriter out;
    out.put_bytes(kMagic, sizeof kMagic);
    out.put<uint16_t>(kVersionMajor);
    out.put<uint16_t>(kVersionMinor);
    out.put<uint32_t>(settings.embed_image ? kFlagEmbeddedImage : 0u);
    out.put<uint64_t>(bvh::image_fingerprint(settings.image));
    out.put<uint64_t>(settings.image.size());
    out.put<uint32_t>(settings_size);
    const traversal::NodeImageView view{settings.image, BVH_NODE_BOX32};
    for (uint32_t word : isa::encode_descriptor(traversal::descriptor_for(view, settings.options)))
        out.put<uint32_t>(word);
    out.put<uint32_t>(settings.options.model.core_flags());
    out.put<uint32_t>(settings.options.stack_limit);
    out.put<uint32_t>(crc32_of(out.bytes().data(), out.bytes().size()));
    return out.bytes();
}

}  // namespace

uint32_t crc32_of(const void* data, size_t bytes, uint32_t crc) {
    const auto* p = static_cast<const Bytef*>(data);
    while (bytes > 0) {  // zlib takes uInt lengths
        const uInt chunk = static_cast<uInt>(std::min<size_t>(bytes, 1u << 30));
        crc = static_cast<uint32_t>(::crc32(crc, p, chunk));
        p += chunk;
        bytes -= chunk;
    }
    return crc;
}

TraceWriter::TraceWriter(std::string path, const TraceSettings& settings)
    : m_path(std::move(path)) {
    try {
        m_file = std::make_unique<output::PartialFile>(m_path, "trace");
        write_preamble(settings);
    } catch (const output::WriteError& error) {  // the partial file is already removed
        throw TraceError(error.what());
    }
}

// The header, the settings block and the embedded image, if any.
void TraceWriter::write_preamble(const TraceSettings& settings) {
    const std::string text = settings.settings.dump();
    const auto header = header_bytes(settings, static_cast<uint32_t>(text.size()));
    write(header.data(), header.size());
    ByteWriter settings_block;
    settings_block.put_bytes(text.data(), text.size());
    settings_block.put<uint32_t>(crc32_of(text.data(), text.size()));
    write(settings_block.bytes().data(), settings_block.bytes().size());
    if (settings.embed_image) {
        std::vector<uint8_t> raw(settings.image.size_bytes());
        std::memcpy(raw.data(), settings.image.data(), raw.size());
        const auto stored = compress(raw);
        ByteWriter image;
        image.put<uint32_t>(static_cast<uint32_t>(stored.size()));
        image.put_bytes(stored.data(), stored.size());
        image.put<uint32_t>(crc32_of(stored.data(), stored.size()));
        write(image.bytes().data(), image.bytes().size());
    }
}

TraceWriter::~TraceWriter() = default;  // an unfinished PartialFile removes itself

void TraceWriter::write(const void* data, size_t size) {
    try {
        m_file->write(data, size);
    } catch (const output::WriteError& error) {
        throw TraceError(error.what());
    }
    m_bytes += size;
}

void TraceWriter::write_batch(std::string_view ray_type, uint32_t bounce,
                              std::span<const BvhTraversalRay> rays,
                              const traversal::TraversalResult& result,
                              std::span<const RangeRead> range_reads) {
    if (result.stream_offsets.size() != rays.size() + 1)
        throw TraceError("a traced batch has no instruction streams (record_streams was off)");
    if (ray_type.size() >= kRayTypeBytes)
        throw TraceError("ray type name too long: " + std::string(ray_type));
    for (size_t i = 0; i < range_reads.size(); ++i)
        if (range_reads[i].ray >= rays.size() ||
            (i > 0 && range_reads[i].ray <= range_reads[i - 1].ray))
            throw TraceError("range reads must name distinct rays of the batch, ascending");
    if (m_dispatches == 0 || ray_type != m_last_type || bounce != m_last_bounce) {
        ++m_dispatches;
        m_last_type = std::string(ray_type);
        m_last_bounce = bounce;
    }
    size_t next_read = 0;
    for (size_t first = 0; first < rays.size(); first += kMaxRaysPerBlock) {
        const size_t count = std::min<size_t>(kMaxRaysPerBlock, rays.size() - first);
        size_t end_read = next_read;
        while (end_read < range_reads.size() && range_reads[end_read].ray < first + count)
            ++end_read;
        write_block(ray_type, bounce, rays, result, first, count,
                    range_reads.subspan(next_read, end_read - next_read));
        next_read = end_read;
    }
    ++m_batches;
}

void TraceWriter::write_block(std::string_view ray_type, uint32_t bounce,
                              std::span<const BvhTraversalRay> rays,
                              const traversal::TraversalResult& result, size_t first, size_t count,
                              std::span<const RangeRead> range_reads) {
    ByteWriter payload;
    payload.put_bytes(rays.data() + first, count * sizeof(BvhTraversalRay));
    payload.put_bytes(result.counters.data() + first, count * sizeof(BvhRayCounters));
    payload.put_bytes(result.hits.data() + first, count * sizeof(BvhTraversalHit));
    const uint64_t instructions =
        result.stream_offsets[first + count] - result.stream_offsets[first];
    for (size_t i = first; i < first + count; ++i) {
        uint32_t previous = 0;
        for (uint64_t k = result.stream_offsets[i]; k < result.stream_offsets[i + 1]; ++k) {
            payload.put_delta(previous, result.stream_pointers[k]);
            previous = result.stream_pointers[k];
        }
    }
    for (const RangeRead& read : range_reads) {
        payload.put<uint32_t>(static_cast<uint32_t>(read.ray - first));
        payload.put<uint32_t>(read.pointer);
    }
    const auto stored = compress(payload.bytes());
    ByteWriter block;
    block.put_bytes("BLK2", 4);
    block.put<uint32_t>(m_batches);
    block.put<uint32_t>(m_dispatches - 1);
    block.put<uint32_t>(bounce);
    block.put<uint32_t>(static_cast<uint32_t>(count));
    block.put<uint32_t>(static_cast<uint32_t>(instructions));
    char type[kRayTypeBytes] = {};
    std::memcpy(type, ray_type.data(), ray_type.size());
    block.put_bytes(type, sizeof type);
    block.put<uint32_t>(static_cast<uint32_t>(range_reads.size()));
    block.put<uint32_t>(static_cast<uint32_t>(payload.bytes().size()));
    block.put<uint32_t>(static_cast<uint32_t>(stored.size()));
    block.put<uint32_t>(crc32_of(block.bytes().data(), block.bytes().size()));
    block.put_bytes(stored.data(), stored.size());
    const uint32_t stored_crc = crc32_of(stored.data(), stored.size());
    block.put<uint32_t>(stored_crc);
    write(block.bytes().data(), block.bytes().size());
    uint8_t crc_bytes[4];
    for (int i = 0; i < 4; ++i) crc_bytes[i] = static_cast<uint8_t>(stored_crc >> (8 * i));
    m_totals.block_crc = crc32_of(crc_bytes, 4, m_totals.block_crc);
    m_totals.blocks += 1;
    m_totals.rays += count;
    m_totals.instructions += instructions;
}

void TraceWriter::finish() {
    ByteWriter footer;
    footer.put_bytes("END1", 4);
    footer.put<uint32_t>(m_totals.blocks);
    footer.put<uint64_t>(m_totals.rays);
    footer.put<uint64_t>(m_totals.instructions);
    footer.put<uint32_t>(m_totals.block_crc);
    footer.put<uint32_t>(crc32_of(footer.bytes().data(), footer.bytes().size()));
    write(footer.bytes().data(), footer.bytes().size());
    try {
        m_file->commit();
    } catch (const output::WriteError& error) {
        throw TraceError(error.what());
    }
}

}  // namespace bvhsim::traces
