// binned_sah_builder.cpp: see binned_sah_builder.h.
//
// Per node: (1) bin every triangle on each axis by centroid (the centroids' bounds came with
// the node from its parent's partition), (2) sweep the bins for the split of least SAH cost
// A(L) N(L) + A(R) N(R), ties to the lower axis and bin, (3) partition the node's range in
// place, gathering each side's centroid bounds. The children's boxes come from the bins (exact
// min/max). Smaller nodes find the same split without clearing every bin (sah_binning.h
// split_without_clearing), a node of two directly (order_two). Of a split node's two children, the
// larger stays with its thread and the smaller, when it has at least `parallel_threshold`
// triangles, goes to a shared queue that the worker threads drain (else it stays with the thread
// too). Only inner nodes are stored, in preorder, so their slots follow from the triangle counts
// (binned_sah_builder.h) and the tree's numbering is the same on any thread count.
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

#include "bvh_x86_clones.h"
#include "sah_binning.h"

namespace bvhsim::bvh {

namespace {

using sah::bin_of;
using sah::bin_scale;
using sah::Box4;
using sah::Box4Storage;
using sah::Float4;
using sah::Int4;
using sah::kInf;
using sah::kMaxBins;
using sah::PrimRef;
using sah::splat;
using sah::Split;

// The per-node work of sah_binning.h, compiled for AVX-512 (x86-64-v4), for AVX2 and for SSE2
// on x86-64 with GCC (bvh_x86_clones.h; Clang and other targets: the portable build only, as
// bvh_vector4.h) and chosen at load time from what the CPU has. Every clone performs the same
// IEEE operations per lane (no contraction), so all give the same splits, boxes, counts and
// orders to the bit, which tests/bvh/sah_binning_cases.h checks clone by clone. Measured:
// docs/bvh_formats.md "Build speed".
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define CLONED __attribute__((BVH_X86_CLONES))
#else
#define CLONED
#endif

CLONED Split find_binned_split_on_host(const PrimRef* refs, std::uint32_t count,
                                       const Box4& centroids, Float4 scale, int bin_count) {
    return sah::find_binned_split(refs, count, centroids, scale, bin_count);
}

CLONED std::uint32_t partition_on_host(PrimRef* refs, std::uint32_t count, const Split& split,
                                       int bin_count, Box4& left_centroids, Box4& right_centroids) {
    return sah::partition_binned(refs, count, split, bin_count, left_centroids, right_centroids);
}

// The split of a node of at most kBinlessNode triangles and its partition, when it needs no
// clearing of every bin (axis -1: none found, nothing moved); 0 when it does (nothing done).
CLONED bool split_without_clearing_on_host(PrimRef* refs, std::uint32_t count,
                                           const Box4& centroids, int bin_count,
                                           Box4& left_centroids, Box4& right_centroids,
                                           Split* split, std::uint32_t* left_count) {
    return sah::split_without_clearing(refs, count, centroids, bin_count, left_centroids,
                                       right_centroids, split, left_count);
}

CLONED void order_two_on_host(PrimRef* refs, const Box4& centroids, int bin_count) {
    sah::order_two(refs, centroids, bin_count);
}

void check_partition(std::uint32_t left_count, const Split& split) {
    if (left_count != split.left_count)
        throw std::logic_error("binned SAH builder: partition disagrees with its bins");
}
// Fewer triangles than this are read in by one thread (starting threads would cost more).
constexpr std::size_t kParallelFill = 1 << 16;

/// A node to split: its slot (preorder, binned_sah_builder.h), its triangles [begin, end), the
/// bounds of their centroids (twice the centroids, see PrimRef) and its box.
struct Task {
    std::uint32_t node;
    std::uint32_t begin, end;
    Box4 centroids;
    Aabb bounds;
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
    void record_node(const Task& task, const Task children[2], std::vector<Task>& stack);
    Split find_split(const Task& task, Float4 scale) const;
    Split halve(const Task& task) const;
    std::uint32_t partition(const Task& task, const Split& split, Box4& left_centroids,
                            Box4& right_centroids);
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
            order_two_on_host(&m_refs[task.begin], task.centroids, m_bins);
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
    if (n == 2) {  // the children are leaves: their boxes and centroids go unread
        order_two_on_host(&m_refs[task.begin], task.centroids, m_bins);
    } else if (std::uint32_t left_count = 0;
               n <= sah::kBinlessNode &&
               split_without_clearing_on_host(&m_refs[task.begin], n, task.centroids, m_bins,
                                              children[0].centroids, children[1].centroids, &split,
                                              &left_count)) {
        if (split.axis >= 0) {
            check_partition(left_count, split);
            middle = task.begin + left_count;
        } else {
            split = halve(task);
            middle = partition(task, split, children[0].centroids, children[1].centroids);
        }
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
    const Split best = find_binned_split_on_host(&m_refs[task.begin], task.end - task.begin,
                                                 task.centroids, scale, m_bins);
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

// Partitions by the split's bins; the halving (axis -1) moves nothing: all centroids coincide, so
// do the halves'.
std::uint32_t Builder::partition(const Task& task, const Split& split, Box4& left_centroids,
                                 Box4& right_centroids) {
    if (split.axis < 0) {
        left_centroids = task.centroids;
        right_centroids = task.centroids;
        return task.begin + split.left_count;
    }
    const std::uint32_t left_count = partition_on_host(
        &m_refs[task.begin], task.end - task.begin, split, m_bins, left_centroids, right_centroids);
    check_partition(left_count, split);
    return task.begin + left_count;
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
