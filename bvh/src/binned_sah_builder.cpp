// binned_sah_builder.cpp: see binned_sah_builder.h.
//
// Per node: (1) bin every triangle on each axis by centroid (the centroids' bounds came with
// the node from its parent's partition), (2) sweep the bins for the split of least SAH cost
// A(L) N(L) + A(R) N(R), ties to the lower axis and bin, (3) partition the node's range in
// place, gathering each side's centroid bounds. The children's boxes come from the bins (exact
// min/max). A node of at most kSmallNode triangles finds the same split by sorting them by bin
// instead (find_split_small). Of a split node's two children, the larger stays with its
// thread and the smaller, when it has at least `parallel_threshold` triangles, goes to a shared
// queue that the worker threads drain (else it stays with the thread too). Only inner nodes are
// stored, in preorder, so their slots follow from the triangle counts (binned_sah_builder.h) and
// the tree's numbering is the same on any thread count.
#include "bvhsim/bvh/binned_sah_builder.h"

#include <algorithm>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace bvhsim::bvh {

namespace {

constexpr int kMaxBins = 64;
// Nodes of at most this many triangles are split without bins (find_split_small).
constexpr std::uint32_t kSmallNode = 16;
// Fewer triangles than this are read in by one thread (starting threads would cost more).
constexpr std::size_t kParallelFill = 1 << 16;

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

/// Uninitialised room for a Box4 (see find_split).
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

/// A node to split: its slot (preorder, binned_sah_builder.h), its triangles [begin, end), the
/// bounds of their centroids (twice the centroids, see PrimRef) and its box.
struct Task {
    std::uint32_t node;
    std::uint32_t begin, end;
    Box4 centroids;
    Aabb bounds;
};

struct Split {
    int axis = -1;  ///< -1: no SAH split (all centroids equal): split the range in half
    int bin = 0;    ///< left side = bins 0..bin
    Box4 left, right;
    std::uint32_t left_count = 0;
    Float4 centroid_lo = splat(0.0f), scale = splat(0.0f);  ///< the binning, for the partition
};

/// Runs task(i) for i < count, on as many threads.
template <typename Task>
void run_chunks(std::size_t count, const Task& task) {
    std::vector<std::thread> helpers;
    for (std::size_t i = 1; i < count; ++i) helpers.emplace_back([&task, i] { task(i); });
    task(0);
    for (std::thread& helper : helpers) helper.join();
}

class Builder {
  public:
    /// Over `count` triangles; box_of(i) is triangle i's box.
    template <typename BoxOf>
    Builder(std::size_t count, const BuildConfig& config, const BoxOf& box_of);
    BinaryBvh run();

  private:
    void worker();
    void build_subtree(Task task);
    void split_node(const Task& task, Task children[2]);
    void order_two(const Task& task);
    void record_node(const Task& task, const Task children[2], std::vector<Task>& stack);
    Split find_split(const Task& task, Float4 scale) const;
    Split find_split_small(const Task& task, Float4 scale, const Int4 bins[]) const;
    Split halve(const Task& task) const;
    std::uint32_t partition(const Task& task, const Split& split, Box4& left_centroids,
                            Box4& right_centroids);
    template <typename GoesLeft>
    std::uint32_t partition_by(const Task& task, const Split& split, const GoesLeft& goes_left,
                               Box4& left_centroids, Box4& right_centroids);
    void push_shared(Task task);

    int m_bins;
    std::size_t m_threshold;
    int m_threads;
    std::size_t m_count;
    std::unique_ptr<PrimRef[]> m_refs;
    std::vector<BinaryNode> m_nodes;
    Aabb m_root_bounds;
    Box4 m_root_centroids;

    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::deque<Task> m_queue;
    int m_busy = 0;
};

template <typename BoxOf>
Builder::Builder(std::size_t count, const BuildConfig& config, const BoxOf& box_of)
    : m_bins(std::clamp(config.bins, 2, kMaxBins)),
      m_threshold(std::max<std::size_t>(config.parallel_threshold, 2)),
      m_threads(config.threads > 0
                    ? config.threads
                    : std::max(1, static_cast<int>(std::thread::hardware_concurrency()))),
      m_count(count),
      m_refs(new PrimRef[count]) {  // left uninitialised: every one is written below
    // Chunks on threads (each page of m_refs first touched by its writer); min and max keep
    // the first (glm) or last (Box4) of equal values in either order of a scan, so merging
    // the chunks in order gives the bits of one scan.
    const std::size_t chunks = count < kParallelFill ? 1 : static_cast<std::size_t>(m_threads);
    std::vector<Aabb> roots(chunks);
    std::vector<Box4> centroids(chunks);
    run_chunks(chunks, [&](std::size_t chunk) {
        const std::size_t begin = count * chunk / chunks, end = count * (chunk + 1) / chunks;
        for (std::size_t i = begin; i < end; ++i) {
            const Aabb box = box_of(i);
            const auto id = static_cast<std::uint32_t>(i);
            float id_bits;
            std::memcpy(&id_bits, &id, 4);
            m_refs[i].lo = Float4{box.lo.x, box.lo.y, box.lo.z, id_bits};
            m_refs[i].hi = Float4{box.hi.x, box.hi.y, box.hi.z, 0.0f};
            roots[chunk].extend(box);
            const Float4 centroid = m_refs[i].centroid2();
            centroids[chunk].extend(centroid, centroid);
        }
    });
    Aabb root;
    for (std::size_t chunk = 0; chunk < chunks; ++chunk) {
        root.extend(roots[chunk]);
        m_root_centroids.extend(centroids[chunk].lo, centroids[chunk].hi);
    }
    m_root_bounds = root;
}

BinaryBvh Builder::run() {
    const Task root{0, 0, static_cast<std::uint32_t>(m_count), m_root_centroids, m_root_bounds};
    // The root's split reads only the triangles: with threads to spare, the node array is
    // allocated and first touched (page faults, zeroing) on another thread meanwhile.
    Task children[2];
    if (m_count > 1 && m_threads > 1) {
        std::exception_ptr allocation_failure;
        std::thread allocate([this, &allocation_failure] {
            try {
                m_nodes.resize(m_count - 1);
            } catch (...) {
                allocation_failure = std::current_exception();
            }
        });
        try {
            split_node(root, children);
        } catch (...) {
            allocate.join();
            throw;
        }
        allocate.join();
        if (allocation_failure) std::rethrow_exception(allocation_failure);
    } else {
        m_nodes.resize(m_count - 1);
        if (m_count > 1) split_node(root, children);
    }
    std::vector<Task> stack;
    if (m_count > 1) record_node(root, children, stack);
    m_queue.insert(m_queue.end(), stack.begin(), stack.end());
    std::vector<std::thread> helpers;
    for (int t = 1; t < m_threads; ++t) helpers.emplace_back([this] { worker(); });
    worker();
    for (std::thread& helper : helpers) helper.join();
    BinaryBvh bvh;
    bvh.nodes = std::move(m_nodes);
    bvh.triangle_order.resize(m_count);
    for (std::size_t i = 0; i < m_count; ++i) bvh.triangle_order[i] = m_refs[i].id();
    return bvh;
}

void Builder::worker() {
    for (;;) {
        Task task;
        {
            std::unique_lock lock(m_mutex);
            m_wake.wait(lock, [&] { return !m_queue.empty() || m_busy == 0; });
            if (m_queue.empty()) return;  // nothing queued and nobody can queue more
            task = m_queue.front();
            m_queue.pop_front();
            ++m_busy;
        }
        build_subtree(task);
        {
            std::lock_guard lock(m_mutex);
            --m_busy;
        }
        m_wake.notify_all();
    }
}

void Builder::push_shared(Task task) {
    {
        std::lock_guard lock(m_mutex);
        m_queue.push_back(task);
    }
    m_wake.notify_one();
}

void Builder::build_subtree(Task root_task) {
    std::vector<Task> stack = {root_task};
    while (!stack.empty()) {
        const Task task = stack.back();
        stack.pop_back();
        if (task.end - task.begin == 1) continue;  // a triangle leaf: nothing stored
        if (task.end - task.begin == 2) {          // the most common inner node: no leaf tasks
            m_nodes[task.node] = {task.bounds, 1};
            order_two(task);
            continue;
        }
        Task children[2];
        split_node(task, children);
        record_node(task, children, stack);
    }
}

// Splits an inner node's triangles; children gets the two halves (preorder slots: the left
// child right after the node, the right child after the left child's inner nodes).
void Builder::split_node(const Task& task, Task children[2]) {
    const std::uint32_t n = task.end - task.begin;
    std::uint32_t middle = task.begin + 1;
    Split split;
    if (n == 2) {
        order_two(task);  // the children are leaves: their boxes and centroids go unread
    } else if (n <= kSmallNode) {
        // The bins of each triangle, found once for the split and the partition.
        const Float4 scale = bin_scale(task.centroids, m_bins);
        const Int4 last_bin = Int4{m_bins - 1, m_bins - 1, m_bins - 1, 0};
        Int4 bins[kSmallNode];
        for (std::uint32_t i = 0; i < n; ++i)
            bins[i] =
                bin_of(m_refs[task.begin + i].centroid2(), task.centroids.lo, scale, last_bin);
        split = find_split_small(task, scale, bins);
        const int axis = split.axis, split_bin = split.bin;
        middle =
            split.axis < 0
                ? partition(task, split, children[0].centroids, children[1].centroids)
                : partition_by(
                      task, split,
                      [&](const PrimRef&, std::uint32_t i) { return bins[i][axis] <= split_bin; },
                      children[0].centroids, children[1].centroids);
    } else {
        split = find_split(task, bin_scale(task.centroids, m_bins));
        middle = partition(task, split, children[0].centroids, children[1].centroids);
    }
    children[0].node = task.node + 1;
    children[0].begin = task.begin;
    children[0].end = middle;
    children[0].bounds = split.left.to_aabb();
    children[1].node = task.node + (middle - task.begin);
    children[1].begin = middle;
    children[1].end = task.end;
    children[1].bounds = split.right.to_aabb();
}

// Writes a split node and hands its children on: to the shared queue when large, else to
// `stack`.
void Builder::record_node(const Task& task, const Task children[2], std::vector<Task>& stack) {
    m_nodes[task.node] = {task.bounds, children[0].end - children[0].begin};
    // The larger child stays with this thread (its triangles were just partitioned: they are
    // still in cache); the smaller goes to the shared queue when it is large enough to hand on.
    // The order of work does not change the tree (node slots follow from the counts).
    const std::uint32_t left_size = children[0].end - children[0].begin;
    const std::uint32_t right_size = children[1].end - children[1].begin;
    const int kept = left_size >= right_size ? 0 : 1;
    const Task& shared = children[1 - kept];
    if (shared.end - shared.begin >= m_threshold && m_threads > 1)
        push_shared(shared);
    else
        stack.push_back(shared);
    stack.push_back(children[kept]);
}

Split Builder::find_split(const Task& task, Float4 scale) const {
    const Box4& centroids = task.centroids;
    const Int4 last_bin = Int4{m_bins - 1, m_bins - 1, m_bins - 1, 0};

    // Only the first m_bins entries are used and initialised: clearing all kMaxBins per node
    // would cost more than the binning of most nodes. Triangles alternate between two sets of
    // bins, merged after: neighbouring triangles often share a bin, and one set would chain
    // each update to the previous one through memory. (Min, max and counts merge exactly.)
    Box4Storage bins[2][3][kMaxBins];
    std::uint32_t counts[2][3][kMaxBins];
    for (int set = 0; set < 2; ++set)
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < m_bins; ++b) {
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
    std::uint32_t i = task.begin;
    for (; i + 1 < task.end; i += 2) {
        bin_triangle(m_refs[i], 0);
        bin_triangle(m_refs[i + 1], 1);
    }
    if (i < task.end) bin_triangle(m_refs[i], 0);
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < m_bins; ++b) {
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
        for (int b = 0; b < m_bins; ++b)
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
    if (best.axis >= 0) return best;
    return halve(task);
}

Split Builder::halve(const Task& task) const {
    // All centroids coincide: any split is as good; halve the range (deterministic).
    Split best;
    best.left_count = (task.end - task.begin) / 2;
    const std::uint32_t middle = task.begin + best.left_count;
    for (std::uint32_t i = task.begin; i < task.end; ++i)
        (i < middle ? best.left : best.right).extend(m_refs[i].lo, m_refs[i].hi);
    return best;
}

// The same split as the bins would give, found without them: on each axis the triangles are
// sorted by bin, and the prefix and suffix boxes of that order at each change of bin are the
// boxes of bins 0..b and of the bins after b (a box union is exact in any order), with the same
// counts, so every candidate split has the bins' cost to the bit and is tried in the same
// order (axes, then bins ascending; strict < keeps the first minimum). A small node has few
// triangles and many empty bins, so clearing and sweeping the bins would cost more.
Split Builder::find_split_small(const Task& task, Float4 scale, const Int4 bins[]) const {
    const Box4& centroids = task.centroids;
    const std::uint32_t n = task.end - task.begin;
    const PrimRef* refs = &m_refs[task.begin];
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
    if (best.axis >= 0) return best;
    return halve(task);
}

// Puts the left triangle of a node of two first: the split find_split_small would
// take (on an axis where their bins differ, one on each side; its cost A(L) + A(R) is the same
// sum, IEEE addition commuting, on every such axis, so the first of them wins, else halve()'s
// split, which keeps the order) and the order partition() would leave.
void Builder::order_two(const Task& task) {
    PrimRef* refs = &m_refs[task.begin];
    const Float4 scale = bin_scale(task.centroids, m_bins);
    const Int4 last_bin = Int4{m_bins - 1, m_bins - 1, m_bins - 1, 0};
    const Int4 bin0 = bin_of(refs[0].centroid2(), task.centroids.lo, scale, last_bin);
    const Int4 bin1 = bin_of(refs[1].centroid2(), task.centroids.lo, scale, last_bin);
    for (int a = 0; a < 3; ++a) {
        if (!(scale[a] > 0.0f) || bin0[a] == bin1[a]) continue;
        Box4 first, second;
        first.extend(refs[0].lo, refs[0].hi);
        second.extend(refs[1].lo, refs[1].hi);
        const std::uint32_t one = 1;
        const double cost = first.filled_half_area() * one + second.filled_half_area() * one;
        if (!(cost < std::numeric_limits<double>::infinity())) return;  // none wins: halve()
        if (bin1[a] < bin0[a]) std::swap(refs[0], refs[1]);
        return;
    }
}

// The partition of libstdc++'s std::partition (bidirectional: from both ends, each triangle
// tested once, a left one found from the end swapped with a right one found from the start),
// written out so that the tree does not depend on the library, and so that each tested
// triangle's centroid goes into its side's centroid bounds: the children's binning needs no
// pass of its own.
std::uint32_t Builder::partition(const Task& task, const Split& split, Box4& left_centroids,
                                 Box4& right_centroids) {
    if (split.axis < 0) {  // all centroids coincide: so do the halves'
        left_centroids = task.centroids;
        right_centroids = task.centroids;
        return task.begin + split.left_count;
    }
    const int axis = split.axis, split_bin = split.bin;
    const Int4 last_bin = Int4{m_bins - 1, m_bins - 1, m_bins - 1, 0};
    return partition_by(
        task, split,
        [&](const PrimRef& ref, std::uint32_t) {
            return bin_of(ref.centroid2(), split.centroid_lo, split.scale, last_bin)[axis] <=
                   split_bin;
        },
        left_centroids, right_centroids);
}

// partition() by goes_left(ref, i) for the triangle ref at position task.begin + i before the
// partition: each triangle is tested once, before any swap moves it.
template <typename GoesLeft>
std::uint32_t Builder::partition_by(const Task& task, const Split& split, const GoesLeft& goes_left,
                                    Box4& left_centroids, Box4& right_centroids) {
    Box4 left, right;
    PrimRef* const base = m_refs.get() + task.begin;
    auto test = [&](const PrimRef* ref) {
        const Float4 centroid = ref->centroid2();
        const bool is_left = goes_left(*ref, static_cast<std::uint32_t>(ref - base));
        (is_left ? left : right).extend(centroid, centroid);
        return is_left;
    };
    PrimRef* first = base;
    PrimRef* last = m_refs.get() + task.end;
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
    const auto result = static_cast<std::uint32_t>(first - m_refs.get());
    if (result - task.begin != split.left_count)
        throw std::logic_error("binned SAH builder: partition disagrees with its bins");
    return result;
}

}  // namespace

namespace {
void check_triangle_count(std::size_t count) {
    if (count == 0) throw std::invalid_argument("cannot build a BVH over no triangles");
    if (count > (1u << 31)) throw std::invalid_argument("more than 2^31 triangles");
}
}  // namespace

BinaryBvh build_binned_sah(std::span<const Aabb> triangle_bounds, const BuildConfig& config) {
    check_triangle_count(triangle_bounds.size());
    Builder builder(triangle_bounds.size(), config,
                    [&](std::size_t i) { return triangle_bounds[i]; });
    return builder.run();
}

BinaryBvh build_scene_binned_sah(const scene::Scene& scene, const BuildConfig& config) {
    check_triangle_count(scene.triangle_count());
    Builder builder(scene.triangle_count(), config,
                    [&](std::size_t t) { return triangle_box(scene, t); });
    return builder.run();
}

}  // namespace bvhsim::bvh
