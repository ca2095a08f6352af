// bvh_image.h: the node memory image (docs/instruction.md §14) and the per-triangle arrays that
// go with it. This is what the instruction reads and what the traversal, the renderers and
// traces use.
//
// Layout (isa_model/core/bvh_layout.h): the root is a box32 node at byte 0 (root pointer
// BVH_NODE_BOX32 = 5); box32 nodes are 128 B, triangle nodes 64 B (type 0, V0..V2 = the
// triangle, its BVH-order index at byte 48, ID dword 9 at byte 60). Order: depth first; when
// a box node is written, its children are allocated together right after everything
// allocated so far, then each box child's subtree is laid out in child order. So a node's
// children are adjacent (one or two cache lines apart) and a subtree follows its parent.
// Empty child slots hold BVH_INVALID_NODE and NaN boxes (as RADV writes them). LOD fields:
// box32 bytes 112..119 = the subtree's triangle range in BVH order, byte 120 = emissive mask.
#pragma once

#include <cstdint>
#include <memory>
#include <new>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "bvh_node_pointer.h"
#include "bvhsim/bvh/node_format.h"

namespace bvhsim::bvh {

/// std::allocator, except that a vector's resize(n) leaves the new elements default-initialised
/// (for integers: not written) instead of zeroing them. The encoder writes every word of the
/// node image, so zero-filling it first (a gigabyte on the city) is a serial pass and its page
/// faults for nothing.
// (No rebind member: C++20's std::allocator has none, so std::allocator_traits rebinds it to
// DefaultInitAllocator<U> by its template argument.)
template <typename T>
struct DefaultInitAllocator : std::allocator<T> {
    DefaultInitAllocator() = default;
    template <typename U>
    DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
    template <typename U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

/// Node memory words: a std::vector whose resize does not zero-fill.
using NodeWords = std::vector<std::uint32_t, DefaultInitAllocator<std::uint32_t>>;

struct BvhImage {
    /// Node memory, word 0 = byte 0.
    NodeWords words;
    /// BVH order index -> original triangle index (Scene::triangles).
    std::vector<std::uint32_t> triangle_order;
    /// Per triangle in BVH order: 1 when emissive (what the emissive masks summarise).
    std::vector<std::uint8_t> emissive;
    /// Per triangle in BVH order: its material (Scene::materials index).
    std::vector<std::uint32_t> materials;
    /// The node formats it was written in (node_format.h).
    NodeFormat format;
    /// Byte offset of the range-record table (docs/bvh_formats.md: a box16 node's triangle
    /// range, 8 B per 64 B node slot, after the last node); 0 when the image has none (no
    /// box16 nodes can be written: the RADV format).
    std::uint64_t range_table_offset = 0;
    /// The coverage table (isa_model/core/bvh_layout.h, docs/bvh_formats.md "Coverage table"):
    /// per node slot of the nodes, the coverage bytes of the node's box per axis. Beside the
    /// node memory, not in it: words, bytes() and the fingerprint do not include it. Empty
    /// unless the build asked for it (BuildConfig::coverage_table).
    std::vector<std::uint32_t> coverage;

    static constexpr std::uint32_t root_pointer() { return BVH_NODE_BOX32; }  // byte 0
    std::size_t triangle_count() const { return triangle_order.size(); }
    std::size_t bytes() const { return words.size() * sizeof(std::uint32_t); }
    /// Bytes of the nodes alone (the range-record table excluded).
    std::size_t node_bytes() const { return range_table_offset ? range_table_offset : bytes(); }
    std::span<const std::uint32_t> memory() const { return words; }
};

/// Fingerprint64 of the node memory bytes (traces carry it, traces/FORMAT.md).
std::uint64_t image_fingerprint(std::span<const std::uint32_t> words);

}  // namespace bvhsim::bvh
