// Small sets of one wave instruction's keys and of a dispatch's lines, for the timing model's
// simulator (simulator.h). Private to the library.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <cstdint>
#include <vector>

namespace bvhsim::timing::detail {

// Distinct 128 B lines touched, as a bitmap over relative line indices, grown on demand.
class LineSet {
  public:
    void clear() { std::fill(m_bits.begin(), m_bits.end(), 0); }
    void insert(uint32_t line) {
        reserve(line);
        insert_reserved(line);
    }
    /// Makes room for lines up to `line`, so that insert_reserved may take them.
    void reserve(uint32_t line) {
        if (line / 64 >= m_bits.size()) m_bits.resize(line / 64 + 1, 0);
    }
    void insert_reserved(uint32_t line) {
        assert(line / 64 < m_bits.size());
        m_bits[line / 64] |= 1ull << (line % 64);
    }
    uint64_t count() const {
        uint64_t total = 0;
        for (uint64_t word : m_bits) total += static_cast<uint64_t>(std::popcount(word));
        return total;
    }

  private:
    std::vector<uint64_t> m_bits;
};

// A set of 32-bit keys for one wave instruction (at most 64 lines or 32 nodes): open
// addressing, cleared in O(1) by moving to a new epoch.
class InstructionKeySet {
  public:
    void clear() {
        if (++m_epoch == 0) {
            m_stamps.fill(0);
            m_epoch = 1;
        }
    }
    /// True when `key` was not yet in the set (and is now).
    bool insert(uint32_t key) {
        uint32_t slot = (key * 0x9E3779B1u) >> (32 - kSlotBits);
        for (; m_stamps[slot] == m_epoch; slot = (slot + 1) & (kSlots - 1)) {
            if (m_keys[slot] == key) return false;
        }
        m_stamps[slot] = m_epoch;
        m_keys[slot] = key;
        return true;
    }

  private:
    static constexpr int kSlotBits = 7;
    static constexpr uint32_t kSlots = 1u << kSlotBits;  // at least twice the keys
    std::array<uint32_t, kSlots> m_keys{};
    std::array<uint32_t, kSlots> m_stamps{};
    uint32_t m_epoch = 0;
};

}  // namespace bvhsim::timing::detail
