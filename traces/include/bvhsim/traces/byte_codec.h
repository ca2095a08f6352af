// Little-endian fixed-width fields and LEB128 varints of zigzag deltas (traces/FORMAT.md).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "bvhsim/traces/trace_format.h"

namespace bvhsim::traces {

class ByteWriter {
  public:
    template <typename T>
    void put(T value) {
        static_assert(std::is_integral_v<T>);
        for (size_t i = 0; i < sizeof(T); ++i)
            m_bytes.push_back(static_cast<uint8_t>(value >> (8 * i)));
    }
    void put_bytes(const void* data, size_t size) {
        const auto* p = static_cast<const uint8_t*>(data);
        m_bytes.insert(m_bytes.end(), p, p + size);
    }
    void put_varint(uint64_t value) {
        while (value >= 0x80) {
            m_bytes.push_back(static_cast<uint8_t>(value | 0x80));
            value >>= 7;
        }
        m_bytes.push_back(static_cast<uint8_t>(value));
    }
    // The zigzag code of a signed difference: small magnitudes give small codes.
    void put_delta(uint32_t previous, uint32_t value) {
        const int64_t delta = static_cast<int64_t>(value) - static_cast<int64_t>(previous);
        put_varint(static_cast<uint64_t>((delta << 1) ^ (delta >> 63)));
    }
    std::vector<uint8_t>& bytes() { return m_bytes; }

  private:
    std::vector<uint8_t> m_bytes;
};

class ByteReader {
  public:
    ByteReader(const uint8_t* data, size_t size, std::string part)
        : m_data(data), m_size(size), m_part(std::move(part)) {}
    template <typename T>
    T get() {
        need(sizeof(T));
        T value = 0;
        for (size_t i = 0; i < sizeof(T); ++i)
            value |= static_cast<T>(static_cast<T>(m_data[m_at + i]) << (8 * i));
        m_at += sizeof(T);
        return value;
    }
    void get_bytes(void* out, size_t size) {
        need(size);
        std::memcpy(out, m_data + m_at, size);
        m_at += size;
    }
    uint64_t get_varint() {
        uint64_t value = 0;
        for (int shift = 0; shift < 64; shift += 7) {
            const uint8_t byte = get<uint8_t>();
            value |= static_cast<uint64_t>(byte & 0x7f) << shift;
            if (!(byte & 0x80)) return value;
        }
        throw TraceError(m_part + ": a varint runs past 64 bits");
    }
    uint32_t get_delta(uint32_t previous) {
        const uint64_t code = get_varint();
        const int64_t delta = static_cast<int64_t>(code >> 1) ^ -static_cast<int64_t>(code & 1);
        const int64_t value = static_cast<int64_t>(previous) + delta;
        if (value < 0 || value > 0xffffffffLL)
            throw TraceError(m_part + ": a node pointer delta leaves 32 bits");
        return static_cast<uint32_t>(value);
    }
    size_t remaining() const { return m_size - m_at; }

  private:
    void need(size_t size) const {
        if (size > m_size - m_at)
            throw TraceError(m_part + ": data runs past its end (corrupted or truncated)");
    }
    const uint8_t* m_data;
    size_t m_size;
    size_t m_at = 0;
    std::string m_part;
};

}  // namespace bvhsim::traces
