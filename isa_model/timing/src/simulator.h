// The timing model's simulator (simulate.h; the event loop in simulate.cpp, the model in a page:
// ../README.md): the machine's state between events. Private to the library.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "bvh_node_pointer.h"  // isa_model/core/
#include "bvhsim/timing/simulate.h"
#include "instruction_key_sets.h"
#include "slot_event_queue.h"

// The simulator's two hot paths, the event loop and an iteration's lanes and lines, each with
// all it calls inlined, are compiled three times on x86-64: for x86-64-v4 (AVX-512), x86-64-v3
// (AVX2, BMI2: three-operand forms, broadcasts, shifts by a register in one instruction) and
// the SSE2 baseline; the loader picks the widest the CPU has, as for the traversal
// (isa_model/core/bvh_x86_clones.h). Their work is integer arithmetic and compares: every clone
// gives the same bits (isa_model/timing/README.md, "Speed").
// GCC takes the clones on the definition (its callers in other files then call the resolved
// symbol), Clang on every declaration, without flatten.
#if defined(__x86_64__) && defined(__clang__)
#define BVHSIM_TIMING_HOT_PATH \
    __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#define BVHSIM_TIMING_HOT_PATH_DECLARATION BVHSIM_TIMING_HOT_PATH
#elif defined(__x86_64__) && defined(__GNUC__)
#define BVHSIM_TIMING_HOT_PATH \
    __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"), flatten))
#define BVHSIM_TIMING_HOT_PATH_DECLARATION
#else
#define BVHSIM_TIMING_HOT_PATH
#define BVHSIM_TIMING_HOT_PATH_DECLARATION
#endif

namespace bvhsim::timing {
namespace detail {

// Event key = cycle << kSlotBits | slot: one integer compare orders by cycle, then slot.
constexpr int kSlotBits = 20;
constexpr uint64_t kMaxCycle = (1ull << (64 - kSlotBits)) - 1;
constexpr uint64_t kNodeSlotBytes = BVH_NODE_ALIGNMENT;  // 64 B: pointer granularity
constexpr int kLineShift = 7;  // 128 B lines: TimingConfig::validate admits no other size

enum class Phase : uint8_t { kNeedWave, kAluReady, kIssue, kData };

// A slot's state, read at each of its events: one event after another of the whole GPU's, so the
// fields every event reads come first and the slot spans four whole host lines (a full GPU's
// slots do not stay in the host's caches between a slot's events).
struct alignas(64) WaveSlot {
    Phase phase = Phase::kAluReady;
    bool first = true;  // no wave yet in this dispatch
    uint32_t cu = 0;
    uint32_t simd = 0;  // index into Simulator::m_simd_free
    uint64_t wave = 0;
    uint64_t wave_start = 0;
    uint64_t iteration = 0;
    uint64_t iterations = 0;  // the longest lane's stream
    uint64_t row_start = 0;
    uint64_t row_size = 0;    // row_sizes[iteration], kept here: the issue's lookups need no load
    uint64_t ra_tail = 0;     // max over RA operations j of (j + pipeline latency)
    uint64_t ra_ops = 0;      // active lanes of this iteration that take an RA operation
    uint64_t active = 0;      // active lanes of this iteration
    uint64_t line_count = 0;  // this iteration's distinct lines (Simulator::slot_lines)
    // The wave's instructions, iteration-major: row k holds the row_sizes[k] pointers of the
    // lanes active in iteration k, in lane order; the current row starts at pointers[row_start].
    // Copied once per wave so that each issue reads one contiguous row instead of 32 scattered
    // streams. A row has at most 32 entries: its size fits a byte, so the sizes of 64 rows
    // share one host cache line.
    std::vector<uint32_t> pointers;
    std::vector<uint8_t> row_sizes;
    WaveInstructionRecord current;
    uint64_t initial_wave = 0;  // the wave it starts a dispatch with (round-robin order)
};
static_assert(sizeof(WaveSlot) <= 256, "a wave slot spans at most four host lines");

struct ComputeUnit {
    uint64_t next_wave = 0;  // waves still to start here: next_wave, += step, < end
    uint64_t step = 1;
    uint64_t end = 0;
    uint64_t l0_free = 0;  // first cycle the L0 tag port takes a new instruction's lookups
    uint64_t ra_free = 0;  // first cycle the ray accelerator takes a new operation
};

}  // namespace detail

class Simulator {
  public:
    Simulator(const TimingConfig& config, uint64_t reference_rays,
              std::vector<WaveInstructionRecord>* records);

    void begin_dispatch(bool lod, uint64_t base_address);
    void append(std::span<const uint64_t> offsets, std::span<const uint32_t> pointers);
    void warm(std::shared_ptr<const WarmLines> lines);
    TimingReport end_dispatch();
    const TimingReport& frame() const { return m_frame; }
    const ScaledGpu& gpu() const { return m_gpu; }
    bool open() const { return m_open; }
    uint64_t base_address() const { return m_base_address; }
    void stop_recording() { m_records = nullptr; }

  private:
    TimingConfig reference_config() const {
        TimingConfig echo = m_config;
        echo.gpu_scale = m_gpu.scale;
        return echo;
    }
    bool dynamic() const { return m_config.wave_distribution == WaveDistribution::kDynamic; }
    void assign_static_waves(uint64_t waves);
    bool wave_available(uint64_t wave) const;
    uint64_t wanted_wave(const detail::WaveSlot& slot) const;
    BVHSIM_TIMING_HOT_PATH_DECLARATION void run_events();
    void drop_consumed_rays();
    void keep_pending(std::span<const uint32_t> pointers);
    // The stream that starts at dispatch offset `offset` (a ray's stream lies in one append).
    const uint32_t* stream_at(uint64_t offset) const {
        if (m_incoming != nullptr && offset >= m_incoming_base)
            return m_incoming + (offset - m_incoming_base);
        return m_pointers.data() + (offset - m_pointer_base);
    }
    void on_need_wave(uint64_t slot_id, uint64_t cycle);
    void transpose_wave(detail::WaveSlot& slot);
    void schedule(uint64_t cycle, uint64_t slot_id, detail::Phase phase);
    void on_alu_ready(uint64_t slot_id, uint64_t cycle);
    void on_issue(uint64_t slot_id, uint64_t cycle);
    void on_data(uint64_t slot_id, uint64_t cycle);
    void prefetch_row(const detail::WaveSlot& slot);
    BVHSIM_TIMING_HOT_PATH_DECLARATION void prepare_iteration(uint64_t slot_id);
    // A box32 spans at most 2 lines: a slot's iteration has at most 2 lines per lane.
    static constexpr uint64_t kSlotLines = 2 * kWaveSize;
    uint32_t* slot_lines(uint64_t slot_id) { return m_slot_lines.data() + slot_id * kSlotLines; }
    const uint32_t* gather_lanes(detail::WaveSlot& slot);
    uint64_t distinct_lines(const uint32_t* pointers, uint64_t count, uint32_t* lines);
    void apply_warm_blocks(uint64_t before_ray, uint64_t cycle);
    void fetch_lines(detail::WaveSlot& slot, const uint32_t* lines, uint64_t count);
    template <uint32_t kL0Ways, uint32_t kOuterWays>
    void fetch_lines_with(detail::WaveSlot& slot, const uint32_t* lines, uint64_t count);
    uint64_t pipeline_latency(uint32_t type) const;
    void book_cache_stats();

    const TimingConfig m_config;  // as given (the full GPU)
    const ScaledGpu m_gpu;
    const TimingConfig m_machine;  // the scaled machine the model runs
    std::vector<WaveInstructionRecord>* m_records;
    CacheHierarchy m_caches;
    bool m_default_ways;  // m_caches.all_ways(4, 16): fetch_lines_with<4, 16>
    std::vector<detail::ComputeUnit> m_cus;
    std::vector<detail::WaveSlot> m_slots;
    std::vector<uint32_t> m_slot_lines;  // kSlotLines per slot: WaveSlot::line_count of them
    std::vector<uint64_t> m_simd_free;   // per CU x SIMD: first cycle free for ALU work
    SlotEventQueue m_events;
    bool m_rescheduled = false;  // the slot whose event runs scheduled its next one
    detail::InstructionKeySet m_instruction_lines;
    detail::InstructionKeySet m_instruction_nodes;
    // The frame.
    bool m_have_origin = false;
    uint64_t m_base_address = 0;
    uint64_t m_first_line = 0;  // lines are counted from the line of node pointer 0
    uint64_t m_frame_end = 0;   // cycle the frame's last dispatch ended
    detail::LineSet m_frame_lines;
    TimingReport m_frame;
    // The open dispatch.
    bool m_open = false;
    bool m_ended = false;  // end_dispatch called: no more rays
    bool m_lod = false;
    std::vector<uint64_t> m_row_cursor;   // transpose_wave: streams per length, then row cursors
    std::array<uint64_t, 8> m_latency{};  // pipeline_latency per node type (range read: 0)
    uint64_t m_start = 0;
    uint64_t m_rays = 0;          // rays appended
    uint64_t m_next_wave = 0;     // dynamic: the next wave after the initial fill
    uint64_t m_initial_left = 0;  // slots still to take their initial wave
    // Rays not yet loaded: ray m_first_pending + i has offsets m_offsets[i] .. [i + 1] into
    // the dispatch's pointers, of which m_pointers[0] is number m_pointer_base.
    uint64_t m_first_pending = 0;
    std::vector<uint64_t> m_offsets{0};
    std::vector<uint32_t> m_pointers;
    uint64_t m_pointer_base = 0;
    // During append: the appended pointers, read in place, from dispatch offset
    // m_incoming_base on (m_pointers ends there).
    const uint32_t* m_incoming = nullptr;
    uint64_t m_incoming_base = 0;
    std::array<CacheLevelStats, kMemoryLevels> m_cache_at_start{};
    // Functional warming (functional_warming.cpp): blocks of lines, each applied when the
    // first wave holding a ray appended after it starts. The lines are shared with the other
    // models of the frame.
    struct WarmBlock {
        uint64_t position = 0;  // rays of the dispatch appended before it
        std::shared_ptr<const WarmLines> lines;
    };
    std::vector<WarmBlock> m_warm_blocks;
    size_t m_warm_applied = 0;  // blocks of m_warm_blocks already applied
    detail::LineSet m_lines;
    TimingReport m_report;
};

}  // namespace bvhsim::timing
