// sah_binning.h: the binned SAH split of a node (binned_sah_builder.cpp), in the four-lane
// vectors it is written in. Private to the builder; a header so that the builder compiles the
// split once per x86-64 clone (bvh_x86_clones.h) and its test compiles it for each clone
// apart (tests/bvh/sah_binning_cases.h), as the box32 lane tests do.
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>

#include "bvhsim/bvh/aabb.h"

// The split is inlined whole into its caller, which picks the instruction set.
#ifndef SAH_BINNING_INLINE
#define SAH_BINNING_INLINE inline __attribute__((always_inline))
#endif

namespace bvhsim::bvh::sah {

constexpr int kMaxBins = 64;

// Four fp32 lanes (GCC/Clang vector extensions: one SSE/NEON register; IEEE per lane, so
// results equal the scalar code's). Lane 3 is unused padding in boxes (it carries the
// triangle index in PrimRef::lo and is never read as a coordinate).
typedef float Float4 __attribute__((vector_size(16)));
typedef int Int4 __attribute__((vector_size(16)));

inline Float4 vmin(Float4 a, Float4 b) {
    return a < b ? a : b;
}
inline Float4 vmax(Float4 a, Float4 b) {
    return a > b ? a : b;
}
inline Float4 splat(float value) {
    return Float4{value, value, value, value};
}
constexpr float kInf = std::numeric_limits<float>::infinity();

/// A box in vector form.
struct Box4 {
    Float4 lo = splat(kInf);
    Float4 hi = splat(-kInf);
    void extend(Float4 lo_bound, Float4 hi_bound) {
        lo = vmin(lo, lo_bound);
        hi = vmax(hi, hi_bound);
    }
    double half_area() const {
        if (lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]) return 0.0;
        return filled_half_area();
    }
    /// half_area() of a box known not to be empty (lo <= hi on each axis).
    double filled_half_area() const {
        const double dx = static_cast<double>(hi[0]) - lo[0];
        const double dy = static_cast<double>(hi[1]) - lo[1];
        const double dz = static_cast<double>(hi[2]) - lo[2];
        return dx * dy + dy * dz + dz * dx;
    }
    Aabb to_aabb() const {
        return {glm::vec3(lo[0], lo[1], lo[2]), glm::vec3(hi[0], hi[1], hi[2])};
    }
};

/// Uninitialised room for a Box4 (see find_binned_split).
union Box4Storage {
    Box4Storage() {}
    Box4Storage& operator=(const Box4& box) {
        value = box;
        return *this;
    }
    Box4 value;
    Box4* operator->() { return &value; }
};

/// A triangle's box; lane 3 of lo holds its original index (bit pattern). centroid2 = lo +
/// hi is twice the centroid, which bins and orders the same way and saves a multiply.
struct PrimRef {
    Float4 lo;
    Float4 hi;
    Float4 centroid2() const { return lo + hi; }
    std::uint32_t id() const {
        std::uint32_t value;
        std::memcpy(&value, reinterpret_cast<const char*>(&lo) + 12, 4);
        return value;
    }
};

/// The bin of each axis for a centroid: min(int((c - lo) * scale), bins - 1). One formula
/// for binning and partitioning, so both always agree.
inline Int4 bin_of(Float4 centroid2, Float4 centroid_lo, Float4 scale, Int4 last_bin) {
    const Int4 bin = __builtin_convertvector((centroid2 - centroid_lo) * scale, Int4);
    return bin < last_bin ? bin : last_bin;
}

/// scale = bins / extent of the centroids on the axes of positive extent, else 0: lane by lane in
/// one register (each lane's quotient is the scalar one; storing lanes one by one and reading the
/// vector back stalls on every node).
inline Float4 bin_scale(const Box4& centroids, int bins) {
    const Float4 extent = centroids.hi - centroids.lo;
    const Int4 positive = (extent > splat(0.0f)) & Int4{-1, -1, -1, 0};
    const Float4 divisor = positive ? extent : splat(1.0f);
    return positive ? splat(static_cast<float>(bins)) / divisor : splat(0.0f);
}

struct Split {
    int axis = -1;  ///< -1: no SAH split (all centroids equal): split the range in half
    int bin = 0;    ///< left side = bins 0..bin
    Box4 left, right;
    std::uint32_t left_count = 0;
    Float4 centroid_lo = splat(0.0f), scale = splat(0.0f);  ///< the binning, for the partition
};

// The SAH split of `count` triangles (more than a few: every set of bins is cleared) whose
// centroids lie in `centroids`, binned by `scale` (bin_scale) into `bin_count` bins per axis.
// Per axis: (1) bin every triangle by centroid, (2) sweep the bins for the split of least SAH
// cost A(L) N(L) + A(R) N(R), ties to the lower axis and bin. axis -1: no axis has two
// non-empty bins (all centroids equal). The children's boxes come from the bins (exact
// min/max).
SAH_BINNING_INLINE Split find_binned_split(const PrimRef* refs, std::uint32_t count,
                                           const Box4& centroids, Float4 scale, int bin_count) {
    const Int4 last_bin = Int4{bin_count - 1, bin_count - 1, bin_count - 1, 0};

    // Only the first bin_count entries are used and initialised: clearing all kMaxBins per node
    // would cost more than the binning of most nodes. Triangles alternate between two sets of
    // bins, merged after: neighbouring triangles often share a bin, and one set would chain
    // each update to the previous one through memory. (Min, max and counts merge exactly.)
    Box4Storage bins[2][3][kMaxBins];
    std::uint32_t counts[2][3][kMaxBins];
    for (int set = 0; set < 2; ++set)
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < bin_count; ++b) {
                bins[set][a][b] = Box4();
                counts[set][a][b] = 0;
            }
    auto bin_triangle = [&](const PrimRef& ref, int set) {
        const Int4 bin = bin_of(ref.centroid2(), centroids.lo, scale, last_bin);
        for (int a = 0; a < 3; ++a) {
            bins[set][a][bin[a]]->extend(ref.lo, ref.hi);
            ++counts[set][a][bin[a]];
        }
    };
    std::uint32_t i = 0;
    for (; i + 1 < count; i += 2) {
        bin_triangle(refs[i], 0);
        bin_triangle(refs[i + 1], 1);
    }
    if (i < count) bin_triangle(refs[i], 0);
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < bin_count; ++b) {
            bins[0][a][b]->extend(bins[1][a][b]->lo, bins[1][a][b]->hi);
            counts[0][a][b] += counts[1][a][b];
        }

    Split best;
    double best_cost = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
        if (!(scale[a] > 0.0f)) continue;
        // The sweeps visit the non-empty bins only. An empty bin b leaves the left side of
        // "split after bin b" as it was after bin b - 1, and the right side too, so its cost
        // and validity repeat the previous split's and, with the strict < below, it never wins:
        // the best split is the same as over every bin, and a small node (most nodes) has few
        // non-empty bins.
        int used[kMaxBins];
        int used_count = 0;
        for (int b = 0; b < bin_count; ++b)
            if (counts[0][a][b] != 0) used[used_count++] = b;
        // Right to left: the box and count of the bins after used[k], for the split after it.
        Box4Storage right_boxes[kMaxBins];  // written before read
        std::uint32_t right_counts[kMaxBins];
        Box4 right;
        std::uint32_t right_count = 0;
        for (int k = used_count - 1; k > 0; --k) {
            const int b = used[k];
            right.extend(bins[0][a][b]->lo, bins[0][a][b]->hi);
            right_count += counts[0][a][b];
            right_boxes[k - 1] = right;
            right_counts[k - 1] = right_count;
        }
        Box4 left;
        std::uint32_t left_count = 0;
        for (int k = 0; k + 1 < used_count; ++k) {  // the last used bin leaves no right side
            const int b = used[k];
            left.extend(bins[0][a][b]->lo, bins[0][a][b]->hi);
            left_count += counts[0][a][b];
            // SAH: A(L) N(L) + A(R) N(R); strict < keeps the first minimum (deterministic).
            const double cost =
                left.half_area() * left_count + right_boxes[k]->half_area() * right_counts[k];
            if (cost < best_cost) {
                best_cost = cost;
                best = {a, b, left, right_boxes[k].value, left_count, centroids.lo, scale};
            }
        }
    }
    return best;
}

/// Nodes of at most this many triangles are split without clearing every bin (find_small_split).
constexpr std::uint32_t kSmallNode = 16;
/// Nodes of at most this many triangles whose bounds need no order (bounds_need_order) are
/// split in their used bins too (find_small_split_in_bins): the binned split's result, without
/// clearing, merging and sweeping every bin.
constexpr std::uint32_t kBinlessNode = 64;

// The same split as the bins would give, found without them: on each axis the triangles are
// sorted by bin, and the prefix and suffix boxes of that order at each change of bin are the
// boxes of bins 0..b and of the bins after b (a box union is exact in any order), with the same
// counts, so every candidate split has the bins' cost to the bit and is tried in the same
// order (axes, then bins ascending; strict < keeps the first minimum). A small node has few
// triangles and many empty bins, so clearing and sweeping the bins would cost more. `bins`:
// each triangle's bins (bin_of); 3 <= count <= kSmallNode.
SAH_BINNING_INLINE Split find_small_split(const PrimRef* refs, std::uint32_t count,
                                          const Box4& centroids, Float4 scale, const Int4 bins[]) {
    const std::uint32_t n = count;
    // keys[a][i] = bin << 8 | triangle: sorting the keys sorts the triangles by bin.
    std::uint32_t keys[3][kSmallNode];
    for (std::uint32_t i = 0; i < n; ++i)
        for (int a = 0; a < 3; ++a) keys[a][i] = static_cast<std::uint32_t>(bins[i][a]) << 8 | i;
    Split best;
    double best_cost = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
        if (!(scale[a] > 0.0f)) continue;
        std::uint32_t* key = keys[a];
        // The keys are distinct, so any sort gives the one order of (bin, triangle); insertion
        // sort, as neighbouring triangles mostly come in bin order already (fewer steps than a
        // counting sort over every bin).
        for (std::uint32_t i = 1; i < n; ++i) {
            const std::uint32_t k = key[i];
            std::uint32_t j = i;
            for (; j > 0 && key[j - 1] > k; --j) key[j] = key[j - 1];
            key[j] = k;
        }
        Box4Storage right_boxes[kSmallNode];  // right_boxes[k]: key[k..n) (written before read)
        Box4 right;
        for (std::uint32_t k = n - 1; k > 0; --k) {
            const PrimRef& ref = refs[key[k] & 0xff];
            right.extend(ref.lo, ref.hi);
            right_boxes[k] = right;
        }
        Box4 left;
        for (std::uint32_t k = 0; k + 1 < n; ++k) {
            const PrimRef& ref = refs[key[k] & 0xff];
            left.extend(ref.lo, ref.hi);
            if ((key[k] >> 8) == (key[k + 1] >> 8)) continue;  // not the end of a bin
            const std::uint32_t left_count = k + 1;
            // Both sides hold a triangle, so neither box is empty.
            const double cost = left.filled_half_area() * left_count +
                                right_boxes[k + 1]->filled_half_area() * (n - left_count);
            if (cost < best_cost) {
                best_cost = cost;
                best = {a,          static_cast<int>(key[k] >> 8),
                        left,       right_boxes[k + 1].value,
                        left_count, centroids.lo,
                        scale};
            }
        }
    }
    return best;
}

// Whether a bound of the triangles' boxes is a zero or a NaN, or a box is inverted (lo > hi).
// Only at zeros and NaNs do min and max depend on the order of their operands (+0 and -0
// compare equal; a NaN compares false): elsewhere equal values have equal bits, so a box union
// has the same bits in any order. And only an inverted box tells half_area() from
// filled_half_area().
SAH_BINNING_INLINE bool bounds_need_order(const PrimRef* refs, std::uint32_t count) {
    Int4 found = Int4{0, 0, 0, 0};
    for (std::uint32_t i = 0; i < count; ++i) {
        const Float4 lo = refs[i].lo, hi = refs[i].hi;
        found |= (lo == splat(0.0f)) | (hi == splat(0.0f)) | (lo != lo) | (hi != hi) | (lo > hi);
    }
    return (found[0] | found[1] | found[2]) != 0;  // lane 3 holds the index, not a bound
}

// find_small_split, and find_binned_split, for triangles whose bounds need no order
// (bounds_need_order), without the sort and without clearing every bin: each axis's triangles
// go into their bins (only the bins used are set), and the sweeps over the used bins make the
// same candidates in the same order (a bin left empty repeats the previous candidate, which
// never wins: find_binned_split), with the same counts, costs and (any order of union giving the
// same bits) boxes. count <= kBinlessNode.
SAH_BINNING_INLINE Split find_small_split_in_bins(const PrimRef* refs, std::uint32_t count,
                                                  const Box4& centroids, Float4 scale,
                                                  const Int4 bins[]) {
    const std::uint32_t n = count;
    Split best;
    double best_cost = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
        if (!(scale[a] > 0.0f)) continue;
        Box4Storage boxes[kMaxBins];  // set before read: bins in `used` only
        std::uint32_t counts[kMaxBins];
        std::uint64_t used = 0;
        for (std::uint32_t i = 0; i < n; ++i) {
            const int b = bins[i][a];
            if (used >> b & 1) {
                boxes[b]->extend(refs[i].lo, refs[i].hi);
                ++counts[b];
            } else {
                boxes[b] = Box4{refs[i].lo, refs[i].hi};
                counts[b] = 1;
                used |= std::uint64_t{1} << b;
            }
        }
        int order[kMaxBins];  // the used bins, ascending
        int used_count = 0;
        for (std::uint64_t rest = used; rest != 0; rest &= rest - 1)
            order[used_count++] = __builtin_ctzll(rest);
        Box4Storage right_boxes[kMaxBins];  // right_boxes[k]: bins order[k..) (written first)
        Box4 right;
        for (int k = used_count - 1; k > 0; --k) {
            right.extend(boxes[order[k]]->lo, boxes[order[k]]->hi);
            right_boxes[k] = right;
        }
        Box4 left;
        std::uint32_t left_count = 0;
        for (int k = 0; k + 1 < used_count; ++k) {
            left.extend(boxes[order[k]]->lo, boxes[order[k]]->hi);
            left_count += counts[order[k]];
            const double cost = left.filled_half_area() * left_count +
                                right_boxes[k + 1]->filled_half_area() * (n - left_count);
            if (cost < best_cost) {
                best_cost = cost;
                best = {a,          order[k],     left, right_boxes[k + 1].value,
                        left_count, centroids.lo, scale};
            }
        }
    }
    return best;
}

// partition_binned() by goes_left(ref, i) for the triangle ref at refs[i] before the partition:
// each triangle is tested once, before any swap moves it. Returns the left count.
template <typename GoesLeft>
SAH_BINNING_INLINE std::uint32_t partition_by(PrimRef* refs, std::uint32_t count,
                                              const GoesLeft& goes_left, Box4& left_centroids,
                                              Box4& right_centroids) {
    Box4 left, right;
    auto test = [&](const PrimRef* ref) {
        const Float4 centroid = ref->centroid2();
        const bool is_left = goes_left(*ref, static_cast<std::uint32_t>(ref - refs));
        (is_left ? left : right).extend(centroid, centroid);
        return is_left;
    };
    PrimRef* first = refs;
    PrimRef* last = refs + count;
    for (;;) {
        for (; first != last && test(first); ++first) {
        }
        if (first == last) break;
        --last;
        for (; first != last && !test(last); --last) {
        }
        if (first == last) break;
        std::swap(*first, *last);
        ++first;
    }
    left_centroids = left;
    right_centroids = right;
    return static_cast<std::uint32_t>(first - refs);
}

// The partition of libstdc++'s std::partition (bidirectional: from both ends, each triangle
// tested once, a left one found from the end swapped with a right one found from the start),
// written out so that the tree does not depend on the library, and so that each tested
// triangle's centroid goes into its side's centroid bounds: the children's binning needs no
// pass of its own. By `split` (axis >= 0) of bin_count bins; returns the left count.
SAH_BINNING_INLINE std::uint32_t partition_binned(PrimRef* refs, std::uint32_t count,
                                                  const Split& split, int bin_count,
                                                  Box4& left_centroids, Box4& right_centroids) {
    const int axis = split.axis, split_bin = split.bin;
    const Int4 last_bin = Int4{bin_count - 1, bin_count - 1, bin_count - 1, 0};
    return partition_by(
        refs, count,
        [&](const PrimRef& ref, std::uint32_t) {
            return bin_of(ref.centroid2(), split.centroid_lo, split.scale, last_bin)[axis] <=
                   split_bin;
        },
        left_centroids, right_centroids);
}

// A node of 3 to kBinlessNode triangles split without clearing every bin (find_small_split or
// find_small_split_in_bins) and, when a split is found (axis >= 0), partitioned by it with the
// bins found once for both: false (nothing done) for a node over kSmallNode triangles whose
// bounds need order, which takes find_binned_split. *left_count: the partition's left count.
SAH_BINNING_INLINE bool split_without_clearing(PrimRef* refs, std::uint32_t count,
                                               const Box4& centroids, int bin_count,
                                               Box4& left_centroids, Box4& right_centroids,
                                               Split* split, std::uint32_t* left_count) {
    const bool ordered = bounds_need_order(refs, count);
    if (ordered && count > kSmallNode) return false;
    const Float4 scale = bin_scale(centroids, bin_count);
    const Int4 last_bin = Int4{bin_count - 1, bin_count - 1, bin_count - 1, 0};
    Int4 bins[kBinlessNode];
    for (std::uint32_t i = 0; i < count; ++i)
        bins[i] = bin_of(refs[i].centroid2(), centroids.lo, scale, last_bin);
    *split = ordered ? find_small_split(refs, count, centroids, scale, bins)
                     : find_small_split_in_bins(refs, count, centroids, scale, bins);
    if (split->axis < 0) return true;
    const int axis = split->axis, split_bin = split->bin;
    *left_count = partition_by(
        refs, count, [&](const PrimRef&, std::uint32_t i) { return bins[i][axis] <= split_bin; },
        left_centroids, right_centroids);
    return true;
}

// Puts the left triangle of a node of two first: the split find_small_split would take (on an
// axis where their bins differ, one on each side; its cost A(L) + A(R) is the same sum, IEEE
// addition commuting, on every such axis, so the first of them wins, else the halving, which
// keeps the order) and the order partition_binned() would leave.
SAH_BINNING_INLINE void order_two(PrimRef* refs, const Box4& centroids, int bin_count) {
    const Float4 scale = bin_scale(centroids, bin_count);
    const Int4 last_bin = Int4{bin_count - 1, bin_count - 1, bin_count - 1, 0};
    const Int4 bin0 = bin_of(refs[0].centroid2(), centroids.lo, scale, last_bin);
    const Int4 bin1 = bin_of(refs[1].centroid2(), centroids.lo, scale, last_bin);
    for (int a = 0; a < 3; ++a) {
        if (!(scale[a] > 0.0f) || bin0[a] == bin1[a]) continue;
        Box4 first, second;
        first.extend(refs[0].lo, refs[0].hi);
        second.extend(refs[1].lo, refs[1].hi);
        const std::uint32_t one = 1;
        const double cost = first.filled_half_area() * one + second.filled_half_area() * one;
        if (!(cost < std::numeric_limits<double>::infinity())) return;  // none wins: halve
        if (bin1[a] < bin0[a]) std::swap(refs[0], refs[1]);
        return;
    }
}

}  // namespace bvhsim::bvh::sah
