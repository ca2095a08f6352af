// coverage_table.cpp: see coverage_table.h.
#include "bvhsim/bvh/coverage_table.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "bvh_layout.h"

namespace bvhsim::bvh {

namespace {

constexpr int kCells = kCoverageCells;

// One face's raster: row j's bit i = cell (i, j) covered; u and v are the two axes other than
// the projection's, in the order a + 1, a + 2 (mod 3).
using FaceMask = std::array<std::uint16_t, kCells>;
using BoxMasks = std::array<FaceMask, 3>;

int u_axis(int a) {
    return (a + 1) % 3;
}
int v_axis(int a) {
    return (a + 2) % 3;
}

// The centre of cell i along an axis of extent [lo, hi].
double cell_centre(double lo, double hi, int i) {
    return lo + (static_cast<double>(i) + 0.5) * (hi - lo) / kCells;
}

// The cells of the axis [lo, hi] whose centres lie in [x_lo, x_hi] (inclusive): first and
// last index, clamped to the grid (first > last: none). Centre i is lo + (i + 0.5) w / kCells,
// so the range is ceil(s(x_lo) - 0.5) .. floor(s(x_hi) - 0.5), s(x) = (x - lo) kCells / w.
struct CellRange {
    int first, last;
};
CellRange cell_range(double lo, double hi, double x_lo, double x_hi) {
    const double scale = kCells / (hi - lo);
    const double first = std::ceil((x_lo - lo) * scale - 0.5);
    const double last = std::floor((x_hi - lo) * scale - 0.5);
    return {static_cast<int>(std::max(first, 0.0)),
            static_cast<int>(std::min(last, static_cast<double>(kCells - 1)))};
}

// Rasterises one triangle's projection along axis a into the face mask of `box`: per row, the
// triangle's extent on the row's centre line (edges crossing it, both ends of an edge lying on
// it), then the columns whose centres lie within. A projection of zero area, or a box of zero
// extent on the face, covers nothing.
void raster_triangle(const CoverageTriangle& tri, const BvhAabb& box, int a, FaceMask& mask) {
    const int u = u_axis(a), v = v_axis(a);
    if (!(box.max[u] > box.min[u]) || !(box.max[v] > box.min[v])) return;
    double pu[3], pv[3];
    for (int k = 0; k < 3; ++k) {
        pu[k] = tri[k][u];
        pv[k] = tri[k][v];
    }
    const double area2 = (pu[1] - pu[0]) * (pv[2] - pv[0]) - (pu[2] - pu[0]) * (pv[1] - pv[0]);
    if (!(area2 != 0.0) || !std::isfinite(area2)) return;
    const CellRange rows = cell_range(box.min[v], box.max[v], std::min({pv[0], pv[1], pv[2]}),
                                      std::max({pv[0], pv[1], pv[2]}));
    for (int j = rows.first; j <= rows.last; ++j) {
        const double c = cell_centre(box.min[v], box.max[v], j);
        double lo = INFINITY, hi = -INFINITY;
        for (int k = 0; k < 3; ++k) {
            const int l = (k + 1) % 3;
            if (pv[k] == pv[l]) {
                if (pv[k] != c) continue;
                lo = std::min({lo, pu[k], pu[l]});
                hi = std::max({hi, pu[k], pu[l]});
            } else if (c >= std::min(pv[k], pv[l]) && c <= std::max(pv[k], pv[l])) {
                const double x = pu[k] + (c - pv[k]) * (pu[l] - pu[k]) / (pv[l] - pv[k]);
                lo = std::min(lo, x);
                hi = std::max(hi, x);
            }
        }
        if (!(lo <= hi)) continue;
        const CellRange columns = cell_range(box.min[u], box.max[u], lo, hi);
        if (columns.first > columns.last) continue;
        const std::uint32_t bits = ((2u << columns.last) - 1u) & ~((1u << columns.first) - 1u);
        mask[j] |= static_cast<std::uint16_t>(bits);
    }
}

void raster_triangle(const CoverageTriangle& tri, const BvhAabb& box, BoxMasks& masks) {
    for (int a = 0; a < 3; ++a) raster_triangle(tri, box, a, masks[a]);
}

// For each cell of the parent's axis [lo, hi], the child cell its centre falls in ([c_lo,
// c_hi] split in kCells), or -1 outside the child.
std::array<int, kCells> cell_map(double lo, double hi, double c_lo, double c_hi) {
    std::array<int, kCells> map;
    for (int i = 0; i < kCells; ++i) {
        const double c = cell_centre(lo, hi, i);
        map[i] = -1;
        if (c >= c_lo && c <= c_hi)
            map[i] = std::min(kCells - 1, static_cast<int>((c - c_lo) / (c_hi - c_lo) * kCells));
    }
    return map;
}

// ORs the child's masks (in its box) into the parent's (in `box`); a child box of zero extent
// in a face's axis covers nothing there.
void resample(const BoxMasks& child, const BvhAabb& child_box, const BvhAabb& box, BoxMasks& out) {
    for (int a = 0; a < 3; ++a) {
        const int u = u_axis(a), v = v_axis(a);
        if (!(child_box.max[u] > child_box.min[u]) || !(child_box.max[v] > child_box.min[v]))
            continue;
        const auto columns = cell_map(box.min[u], box.max[u], child_box.min[u], child_box.max[u]);
        const auto rows = cell_map(box.min[v], box.max[v], child_box.min[v], child_box.max[v]);
        // parent_columns[k]: the parent's columns whose centres fall in child column k.
        std::array<std::uint32_t, kCells> parent_columns{};
        for (int i = 0; i < kCells; ++i)
            if (columns[i] >= 0) parent_columns[columns[i]] |= 1u << i;
        for (int j = 0; j < kCells; ++j) {
            if (rows[j] < 0) continue;
            std::uint32_t source = child[a][rows[j]], bits = 0;
            for (; source != 0; source &= source - 1)
                bits |= parent_columns[std::countr_zero(source)];
            out[a][j] |= static_cast<std::uint16_t>(bits);
        }
    }
}

std::uint32_t coverage_byte(const FaceMask& mask) {
    int cells = 0;
    for (std::uint16_t row : mask) cells += std::popcount(row);
    return static_cast<std::uint32_t>((255 * cells + 128) / (kCells * kCells));
}

std::uint32_t entry_word(const BoxMasks& masks) {
    return coverage_byte(masks[0]) | coverage_byte(masks[1]) << 8 | coverage_byte(masks[2]) << 16;
}

// The walk: first the boxes above kCutDepth are walked to collect the boxes at it (kCollect),
// then those subtrees are covered in parallel (kWhole: each writes its own nodes' entries only),
// then the boxes above the cut are covered (kTop), taking the cut boxes' masks from their tasks
// in the same walk order. The entries are the same on any thread count.
class TableBuilder {
  public:
    TableBuilder(std::span<const std::uint32_t> words, std::uint64_t node_bytes)
        : m_words(words),
          m_node_bytes(node_bytes),
          m_table(node_bytes / 64 * BVH_COVERAGE_WORDS_PER_SLOT, 0u) {}

    std::vector<std::uint32_t> run(int threads);

  private:
    enum class Phase { kCollect, kWhole, kTop };
    // The masks of node `pointer` in `box` (its box as its parent stores it); writes its entry
    // and its triangle children's (not in kCollect).
    BoxMasks cover(std::uint32_t pointer, const BvhAabb& box, int depth, Phase phase);
    CoverageTriangle triangle(std::uint32_t pointer) const;
    void check_node(std::uint32_t pointer) const;

    static constexpr int kCutDepth = 3;
    std::span<const std::uint32_t> m_words;
    std::uint64_t m_node_bytes;
    std::vector<std::uint32_t> m_table;
    struct Task {
        std::uint32_t pointer;
        BvhAabb box;
        BoxMasks masks;
    };
    std::vector<Task> m_tasks;
    std::size_t m_next_task = 0;  // kTop: the next cut box's task
};

void TableBuilder::check_node(std::uint32_t pointer) const {
    const std::uint32_t type = bvh_node_type(pointer);
    const std::uint64_t end = bvh_node_byte_offset(pointer) + 64ull * bvh_node_slots(type);
    if (end > m_node_bytes || type >= BVH_NODE_USER_0)
        throw std::invalid_argument("coverage table: a child pointer outside the nodes");
}

CoverageTriangle TableBuilder::triangle(std::uint32_t pointer) const {
    CoverageTriangle tri;
    const std::uint64_t word = bvh_node_byte_offset(pointer) / 4;
    for (std::uint32_t k = 0; k < 3; ++k)
        for (std::uint32_t a = 0; a < 3; ++a)
            tri[k][a] = bvh_as_f32(
                m_words[word + 3 * bvh_triangle_vertex_slot(bvh_node_type(pointer), k) + a]);
    return tri;
}

BoxMasks TableBuilder::cover(std::uint32_t pointer, const BvhAabb& box, int depth, Phase phase) {
    BoxMasks masks{};
    if (depth == kCutDepth && phase == Phase::kCollect) {
        m_tasks.push_back({pointer, box, {}});
        return masks;
    }
    if (depth == kCutDepth && phase == Phase::kTop) return m_tasks[m_next_task++].masks;
    const bool write = phase != Phase::kCollect;
    const BvhNodeMemory memory{m_words.data(), m_words.size(), nullptr, 0};
    const std::uint64_t node_word = bvh_node_byte_offset(pointer) / 4;
    const std::uint32_t type = bvh_node_type(pointer);
    for (std::uint32_t i = 0; i < 4; ++i) {
        const std::uint32_t child = m_words[node_word + BVH_BOX32_CHILD_WORD + i];
        if (child == BVH_INVALID_NODE) continue;
        check_node(child);
        const BvhAabb child_box = bvh_child_box(&memory, node_word, type, i);
        if (bvh_is_triangle_type(bvh_node_type(child))) {
            if (!write) continue;
            // A pair's one pointer (type 1) stands for both its triangles.
            BoxMasks own{};
            const std::uint32_t triangles[2] = {child, bvh_pair_triangle_0(child)};
            for (int t = 0; t < (bvh_is_pair_pointer(child) ? 2 : 1); ++t) {
                const CoverageTriangle tri = triangle(triangles[t]);
                raster_triangle(tri, child_box, own);
                raster_triangle(tri, box, masks);
            }
            m_table[bvh_coverage_entry_word(child)] = entry_word(own);
        } else {
            const BoxMasks below = cover(child, child_box, depth + 1, phase);
            if (write) resample(below, child_box, box, masks);
        }
    }
    if (write && depth > 0) m_table[bvh_coverage_entry_word(pointer)] = entry_word(masks);
    return masks;
}

std::vector<std::uint32_t> TableBuilder::run(int threads) {
    if (m_node_bytes < 128) return std::move(m_table);
    const BvhAabb root{{0, 0, 0}, {0, 0, 0}};  // the root's own entry is never read
    cover(BVH_NODE_BOX32, root, 0, Phase::kCollect);
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t t; (t = next.fetch_add(1)) < m_tasks.size();)
            m_tasks[t].masks = cover(m_tasks[t].pointer, m_tasks[t].box, kCutDepth, Phase::kWhole);
    };
    std::vector<std::thread> helpers;
    if (threads <= 0) threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    const int wanted = std::min<int>(threads, static_cast<int>(m_tasks.size()));
    for (int t = 1; t < wanted; ++t) helpers.emplace_back(worker);
    worker();
    for (std::thread& helper : helpers) helper.join();
    cover(BVH_NODE_BOX32, root, 0, Phase::kTop);
    return std::move(m_table);
}

}  // namespace

std::array<std::uint8_t, 3> face_coverage(std::span<const CoverageTriangle> triangles,
                                          const BvhAabb& box) {
    BoxMasks masks{};
    for (const CoverageTriangle& tri : triangles) raster_triangle(tri, box, masks);
    return {static_cast<std::uint8_t>(coverage_byte(masks[0])),
            static_cast<std::uint8_t>(coverage_byte(masks[1])),
            static_cast<std::uint8_t>(coverage_byte(masks[2]))};
}

std::vector<std::uint32_t> coverage_table(std::span<const std::uint32_t> words,
                                          std::uint64_t node_bytes, int threads) {
    if (node_bytes > words.size() * sizeof(std::uint32_t) || node_bytes % 64 != 0)
        throw std::invalid_argument("coverage table: node bytes outside the image");
    return TableBuilder(words, node_bytes).run(threads);
}

}  // namespace bvhsim::bvh
