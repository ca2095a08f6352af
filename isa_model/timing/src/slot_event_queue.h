// The timing model's event order (simulate.cpp): each wave slot has at most one pending event,
// keyed cycle << kSlotBits | slot, and the loop always takes the smallest key. A winner tree over
// the slots holds them: a slot's new key replays one leaf-to-root path (log2 slots
// compares, no moves), where a binary heap needed a pop and a push per event; the order is the
// same total order of (cycle, slot).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace bvhsim::timing {

class SlotEventQueue {
  public:
    static constexpr uint64_t kNone = ~uint64_t{0};  // a slot without a pending event

    explicit SlotEventQueue(uint64_t slots = 1) {
        while (m_leaves < slots) m_leaves *= 2;
        m_tree.assign(2 * m_leaves, kNone);
    }
    bool empty() const { return m_tree[1] == kNone; }
    /// The smallest key (kNone when empty).
    uint64_t top() const { return m_tree[1]; }
    /// Sets the pending key of `slot` (kNone: no event).
    void set(uint64_t slot, uint64_t key) {
        uint64_t node = m_leaves + slot;
        m_tree[node] = key;
        // The path's minimum is carried up in a register: each level loads only the sibling,
        // which does not wait for the store just made below it.
        uint64_t best = key;
        for (; node > 1; node /= 2) {
            best = std::min(best, m_tree[node ^ 1]);
            m_tree[node / 2] = best;
        }
    }

  private:
    uint64_t m_leaves = 1;
    std::vector<uint64_t> m_tree;  // m_tree[1] is the root; leaves at m_leaves + slot
};

}  // namespace bvhsim::timing
