// The byte codec of traces (traces/FORMAT.md): zigzag deltas of node pointers in LEB128
// varints. A delta that leaves the 32-bit range at either end is corruption and must be
// reported, not wrapped; the file CRCs cannot show this, so the decoder is tested directly.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "bvhsim/traces/byte_codec.h"

namespace bvhsim::traces {
namespace {

// The bytes of one zigzag-coded delta.
std::vector<uint8_t> encoded_delta(int64_t delta) {
    ByteWriter writer;
    writer.put_varint(static_cast<uint64_t>((delta << 1) ^ (delta >> 63)));
    return writer.bytes();
}

uint32_t decode_delta(const std::vector<uint8_t>& bytes, uint32_t previous) {
    ByteReader reader(bytes.data(), bytes.size(), "test stream");
    return reader.get_delta(previous);
}

TEST(ByteCodec, DeltasRoundTripAcrossTheWholeRange) {
    const uint32_t values[] = {0u, 1u, 5u, 0x7fffffffu, 0x80000000u, 0xfffffffeu, 0xffffffffu};
    for (uint32_t previous : values) {
        for (uint32_t value : values) {
            ByteWriter writer;
            writer.put_delta(previous, value);
            EXPECT_EQ(decode_delta(writer.bytes(), previous), value) << previous << " -> " << value;
        }
    }
}

TEST(ByteCodec, SmallDeltasTakeOneByte) {
    ByteWriter writer;
    writer.put_delta(100, 99);   // -1 -> zigzag 1
    writer.put_delta(100, 163);  // +63 -> zigzag 126
    EXPECT_EQ(writer.bytes(), (std::vector<uint8_t>{1, 126}));
}

TEST(ByteCodec, DeltaBelowZeroIsCorruption) {
    EXPECT_THROW(decode_delta(encoded_delta(-1), 0u), TraceError);
    EXPECT_THROW(decode_delta(encoded_delta(-6), 5u), TraceError);
    EXPECT_EQ(decode_delta(encoded_delta(-5), 5u), 0u) << "down to exactly 0 is fine";
}

TEST(ByteCodec, DeltaAbove32BitsIsCorruption) {
    EXPECT_THROW(decode_delta(encoded_delta(1), 0xffffffffu), TraceError);
    EXPECT_THROW(decode_delta(encoded_delta(0x100000000LL), 0u), TraceError);
    EXPECT_EQ(decode_delta(encoded_delta(1), 0xfffffffeu), 0xffffffffu);
}

TEST(ByteCodec, TheErrorNamesThePart) {
    try {
        decode_delta(encoded_delta(-1), 0u);
        FAIL() << "no error";
    } catch (const TraceError& error) {
        EXPECT_NE(std::string(error.what()).find("test stream"), std::string::npos) << error.what();
    }
}

TEST(ByteCodec, TruncatedAndOverlongVarintsAreCorruption) {
    std::vector<uint8_t> truncated = {0x80, 0x80};  // continuation bits with no last byte
    ByteReader short_reader(truncated.data(), truncated.size(), "t");
    EXPECT_THROW(short_reader.get_varint(), TraceError);
    std::vector<uint8_t> overlong(10, 0x80);  // 70 bits of continuation
    overlong.push_back(0);
    ByteReader long_reader(overlong.data(), overlong.size(), "t");
    EXPECT_THROW(long_reader.get_varint(), TraceError);
}

}  // namespace
}  // namespace bvhsim::traces
