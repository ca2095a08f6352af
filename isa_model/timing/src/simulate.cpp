// The event loop of the timing model (simulate.h; the model in a page: ../README.md).
//
// Each resident wave slot is a small state machine with exactly one pending event:
//   ALU_READY -> (its SIMD free) ALU work -> ISSUE -> (L0 port free) line lookups -> DATA
//   -> (ray accelerator free) RA operations -> ALU_READY of the next iteration, or the wave ends
//   and the slot takes the CU's next wave.
// Events are processed in (cycle, slot) order from one min-heap, so every shared resource (SIMD,
// L0 port, RA, the caches, DRAM) sees its requests in time order and the run is deterministic.
#include <algorithm>
#include <array>
#include <bit>
#include <functional>
#include <queue>
#include <stdexcept>
#include <vector>

#include "bvh_node_pointer.h"  // isa_model/core/
#include "bvhsim/timing/simulate.h"

namespace bvhsim::timing {
namespace {

// Event key = cycle << kSlotBits | slot: one integer compare orders by cycle, then slot.
constexpr int kSlotBits = 20;
constexpr uint64_t kMaxCycle = (1ull << (64 - kSlotBits)) - 1;
constexpr uint64_t kNodeSlotBytes = BVH_NODE_ALIGNMENT;  // 64 B: pointer granularity
constexpr int kLineShift = 7;  // 128 B lines: TimingConfig::validate admits no other size

enum class Phase : uint8_t { kAluReady, kIssue, kData };

struct WaveSlot {
    uint64_t cu = 0;
    uint64_t simd = 0;  // index into Simulator::m_simd_free
    bool busy = false;
    Phase phase = Phase::kAluReady;
    uint64_t wave = 0;
    uint64_t wave_start = 0;
    uint64_t iteration = 0;
    uint64_t iterations = 0;  // the longest lane's stream
    // The wave's instructions, iteration-major: row k holds the pointers of the lanes active in
    // iteration k, in lane order, at pointers[row_begin[k] .. row_begin[k + 1]). Copied once
    // per wave so that each issue reads one contiguous row instead of 32 scattered streams.
    std::vector<uint32_t> pointers;
    std::vector<uint64_t> row_begin;
    uint64_t ra_tail = 0;  // max over active lanes j of (j + pipeline latency)
    WaveInstructionRecord current;
};

struct ComputeUnit {
    uint64_t next_wave = 0;  // waves still to start here: next_wave, += step, < end
    uint64_t step = 1;
    uint64_t end = 0;
    uint64_t l0_free = 0;  // first cycle the L0 tag port takes a new instruction's lookups
    uint64_t ra_free = 0;  // first cycle the ray accelerator takes a new operation
};

// Distinct 128 B lines touched, as a bitmap over the streams' address range (relative lines).
class LineSet {
  public:
    void reset(uint64_t line_count) { m_bits.assign(line_count / 64 + 1, 0); }
    void insert(uint32_t line) { m_bits[line / 64] |= 1ull << (line % 64); }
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

class Simulator {
  public:
    Simulator(const InstructionStreams& streams, const TimingConfig& config,
              std::vector<WaveInstructionRecord>* records)
        : m_streams(streams), m_config(config), m_records(records), m_caches(config) {}

    TimingReport run();

  private:
    void assign_waves(uint64_t waves);
    void scan_address_range();
    bool load_next_wave(WaveSlot& slot, uint64_t cycle);
    void transpose_wave(WaveSlot& slot);
    void schedule(uint64_t cycle, uint64_t slot_id, Phase phase);
    void on_alu_ready(uint64_t slot_id, uint64_t cycle);
    void on_issue(uint64_t slot_id, uint64_t cycle);
    void on_data(uint64_t slot_id, uint64_t cycle);
    uint64_t gather_lanes(WaveSlot& slot, uint32_t* pointers);
    uint64_t distinct_lines(const uint32_t* pointers, uint64_t count, uint32_t* lines);
    void fetch_lines(WaveSlot& slot, const uint32_t* lines, uint64_t count);
    uint64_t pipeline_latency(uint32_t type) const;
    TimingReport make_report() const;

    const InstructionStreams& m_streams;
    const TimingConfig& m_config;
    std::vector<WaveInstructionRecord>* m_records;
    CacheHierarchy m_caches;
    std::vector<ComputeUnit> m_cus;
    std::vector<WaveSlot> m_slots;
    std::vector<uint64_t> m_simd_free;  // per CU x SIMD: first cycle free for ALU work
    std::priority_queue<uint64_t, std::vector<uint64_t>, std::greater<>> m_events;
    uint64_t m_first_line = 0;  // lines are counted from the lowest line the streams touch
    LineSet m_lines;
    InstructionKeySet m_instruction_lines;
    InstructionKeySet m_instruction_nodes;
    TimingReport m_report;
};

// Streams are ray-major; waves take 32 consecutive rays. See WaveDistribution.
void Simulator::assign_waves(uint64_t waves) {
    const uint64_t cus = m_config.compute_units;
    m_cus.assign(cus, ComputeUnit{});
    const uint64_t block = (waves + cus - 1) / cus;
    for (uint64_t cu = 0; cu < cus; ++cu) {
        ComputeUnit& unit = m_cus[cu];
        if (m_config.wave_distribution == WaveDistribution::kRoundRobin) {
            unit.next_wave = cu;
            unit.step = cus;
            unit.end = waves;
        } else {
            unit.next_wave = std::min(cu * block, waves);
            unit.end = std::min(unit.next_wave + block, waves);
        }
    }
}

void Simulator::scan_address_range() {
    uint32_t low = ~0u;
    uint32_t high = 0;
    for (uint32_t pointer : m_streams.node_pointers) {
        low = std::min(low, pointer & ~7u);
        high = std::max(high, pointer & ~7u);
    }
    if (m_streams.node_pointers.empty()) low = high = 0;
    const uint64_t base = m_streams.base_address;
    m_first_line = (base + bvh_node_byte_offset(low)) >> kLineShift;
    m_lines.reset(((base + bvh_node_byte_offset(high) + 2 * kNodeSlotBytes - 1) >> kLineShift) -
                  m_first_line + 1);
}

bool Simulator::load_next_wave(WaveSlot& slot, uint64_t cycle) {
    ComputeUnit& unit = m_cus[slot.cu];
    if (unit.next_wave >= unit.end) {
        slot.busy = false;
        return false;
    }
    slot.busy = true;
    slot.wave = unit.next_wave;
    unit.next_wave += unit.step;
    slot.wave_start = cycle;
    slot.iteration = 0;
    transpose_wave(slot);
    return true;
}

void Simulator::transpose_wave(WaveSlot& slot) {
    const uint64_t first_ray = slot.wave * kWaveSize;
    const uint64_t lanes = std::min<uint64_t>(kWaveSize, ray_count(m_streams) - first_ray);
    const uint64_t* offsets = m_streams.offsets.data() + first_ray;
    slot.iterations = 0;
    for (uint64_t lane = 0; lane < lanes; ++lane) {
        slot.iterations = std::max(slot.iterations, offsets[lane + 1] - offsets[lane]);
    }
    slot.pointers.resize(offsets[lanes] - offsets[0]);
    slot.row_begin.resize(slot.iterations + 1);
    uint64_t written = 0;
    for (uint64_t k = 0; k < slot.iterations; ++k) {
        slot.row_begin[k] = written;
        for (uint64_t lane = 0; lane < lanes; ++lane) {
            const uint64_t index = offsets[lane] + k;
            if (index < offsets[lane + 1])
                slot.pointers[written++] = m_streams.node_pointers[index];
        }
    }
    slot.row_begin[slot.iterations] = written;
}

void Simulator::schedule(uint64_t cycle, uint64_t slot_id, Phase phase) {
    if (cycle > kMaxCycle) throw std::overflow_error("timing model: cycle count overflow");
    m_slots[slot_id].phase = phase;
    m_events.push(cycle << kSlotBits | slot_id);
}

// The wave's previous result is back (or the wave just started): run the loop's ALU work on
// the wave's SIMD, or end the wave when no lane has an instruction left.
void Simulator::on_alu_ready(uint64_t slot_id, uint64_t cycle) {
    WaveSlot& slot = m_slots[slot_id];
    while (slot.iteration == slot.iterations) {
        m_report.wave_cycles += cycle - slot.wave_start;
        m_report.total_cycles = std::max(m_report.total_cycles, cycle);
        if (!load_next_wave(slot, cycle)) return;
    }
    uint64_t& simd_free = m_simd_free[slot.simd];
    const uint64_t alu_start = std::max(cycle, simd_free);
    simd_free = alu_start + m_config.alu_cycles_per_iteration;
    slot.current = WaveInstructionRecord{};
    slot.current.alu_ready = cycle;
    slot.current.alu_start = alu_start;
    slot.current.issue = simd_free;
    schedule(simd_free, slot_id, Phase::kIssue);
}

uint64_t Simulator::pipeline_latency(uint32_t type) const {
    if (bvh_is_triangle_type(type)) return m_config.triangle_latency_cycles;
    // MODEL: user nodes (6-7) are fetched and take a box-latency operation; the traversal of
    // DESIGN §6 never issues them.
    const bool lod_box = m_streams.lod && bvh_is_box_type(type);
    return m_config.box_latency_cycles + (lod_box ? m_config.lod_extra_cycles : 0);
}

// Copies the active lanes' node pointers (lane order) and works out the RA operation timing.
uint64_t Simulator::gather_lanes(WaveSlot& slot, uint32_t* pointers) {
    const uint32_t* row = slot.pointers.data() + slot.row_begin[slot.iteration];
    const uint64_t active = slot.row_begin[slot.iteration + 1] - slot.row_begin[slot.iteration];
    slot.ra_tail = 0;
    for (uint64_t j = 0; j < active; ++j) {
        const uint32_t type = bvh_node_type(row[j]);
        // Operation j enters the RA pipeline j cycles after the first.
        slot.ra_tail = std::max(slot.ra_tail, j + pipeline_latency(type));
        m_report.box_instructions += bvh_is_box_type(type) ? 1 : 0;
        m_report.triangle_instructions += bvh_is_triangle_type(type) ? 1 : 0;
        pointers[j] = row[j];
    }
    // The wave's next row is read hundreds of events later: ask for it now.
    __builtin_prefetch(row + active);
    return active;
}

// The distinct lines of the distinct nodes of one wave instruction, in lane order of first use
// (relative line indices). Same node, same fetch; a box16 and a box32 at one index, which no
// BVH holds, fetch the size of the first.
uint64_t Simulator::distinct_lines(const uint32_t* pointers, uint64_t count, uint32_t* lines) {
    m_instruction_lines.clear();
    m_instruction_nodes.clear();
    uint64_t distinct = 0;
    for (uint64_t j = 0; j < count; ++j) {
        // Neighbouring lanes often share a node (a cheap test before the set's).
        if (j > 0 && pointers[j] == pointers[j - 1]) continue;
        if (!m_instruction_nodes.insert(bvh_node_index(pointers[j]))) continue;
        ++m_report.node_fetches;
        const uint64_t first = m_streams.base_address + bvh_node_byte_offset(pointers[j]);
        const uint64_t last = first + bvh_node_slots(bvh_node_type(pointers[j])) * kNodeSlotBytes;
        for (uint64_t line_index = first >> kLineShift; line_index <= (last - 1) >> kLineShift;
             ++line_index) {
            const auto line = static_cast<uint32_t>(line_index - m_first_line);
            if (m_instruction_lines.insert(line)) lines[distinct++] = line;
        }
    }
    return distinct;
}

// Looks the lines up, one L0 port slot each, and records when the last one arrives.
void Simulator::fetch_lines(WaveSlot& slot, const uint32_t* lines, uint64_t count) {
    ComputeUnit& unit = m_cus[slot.cu];
    WaveInstructionRecord& record = slot.current;
    record.lookup_start = std::max(record.issue, unit.l0_free);
    const uint64_t per_cycle = m_config.l0_lines_per_cycle;
    uint64_t cycle = record.lookup_start;
    uint64_t in_this_cycle = 0;  // lookups so far in `cycle` (no division per line)
    for (uint64_t j = 0; j < count; ++j) {
        if (in_this_cycle == per_cycle) {
            ++cycle;
            in_this_cycle = 0;
        }
        ++in_this_cycle;
        const LineAccess access = m_caches.access(slot.cu, lines[j], cycle);
        m_lines.insert(lines[j]);
        if (access.data_ready > record.data_ready ||
            (access.data_ready == record.data_ready && access.level > record.critical_level)) {
            record.data_ready = access.data_ready;
            record.critical_level = access.level;
        }
    }
    record.unique_lines = count;
    unit.l0_free = record.lookup_start + (count + per_cycle - 1) / per_cycle;
}

void Simulator::on_issue(uint64_t slot_id, uint64_t cycle) {
    WaveSlot& slot = m_slots[slot_id];
    std::array<uint32_t, kWaveSize> pointers;
    const uint64_t active = gather_lanes(slot, pointers.data());
    slot.current.wave = slot.wave;
    slot.current.cu = slot.cu;
    slot.current.iteration = slot.iteration;
    slot.current.active_lanes = active;
    slot.current.issue = cycle;
    std::array<uint32_t, 2 * kWaveSize> lines;  // a box32 spans at most 2 lines
    fetch_lines(slot, lines.data(), distinct_lines(pointers.data(), active, lines.data()));
    m_report.lane_instructions += active;
    ++m_report.wave_instructions;
    schedule(slot.current.data_ready, slot_id, Phase::kData);
}

// All node data is back: the ray accelerator takes one operation per active lane and cycle.
void Simulator::on_data(uint64_t slot_id, uint64_t cycle) {
    WaveSlot& slot = m_slots[slot_id];
    WaveInstructionRecord& record = slot.current;
    ComputeUnit& unit = m_cus[slot.cu];
    record.ra_start = std::max(cycle, unit.ra_free);
    unit.ra_free = record.ra_start + record.active_lanes;
    record.done = record.ra_start + slot.ra_tail;
    m_report.ra_busy_cycles += record.active_lanes;

    LatencyBreakdown& latency = m_report.latency;
    latency.alu_wait += record.alu_start - record.alu_ready;
    latency.alu += record.issue - record.alu_start;
    latency.l0_wait += record.lookup_start - record.issue;
    latency.memory[static_cast<int>(record.critical_level)] +=
        record.data_ready - record.lookup_start;
    latency.ra_wait += record.ra_start - record.data_ready;
    latency.ra += record.done - record.ra_start;
    if (m_records != nullptr) m_records->push_back(record);

    ++slot.iteration;
    schedule(record.done, slot_id, Phase::kAluReady);
}

TimingReport Simulator::run() {
    validate_streams(m_streams);
    m_config.validate();
    const uint64_t rays = ray_count(m_streams);
    const uint64_t waves = (rays + kWaveSize - 1) / kWaveSize;
    if (m_config.compute_units * m_config.waves_per_cu >= (1ull << kSlotBits)) {
        throw std::invalid_argument("timing config: too many wave slots");
    }
    m_report.lod = m_streams.lod;
    m_report.rays = rays;
    m_report.waves = waves;
    m_report.user_instructions = 0;
    assign_waves(waves);
    scan_address_range();

    const uint64_t slots_per_cu = m_config.waves_per_cu;
    m_slots.assign(m_config.compute_units * slots_per_cu, WaveSlot{});
    m_simd_free.assign(m_config.compute_units * m_config.simds_per_cu, 0);
    for (uint64_t id = 0; id < m_slots.size(); ++id) {
        WaveSlot& slot = m_slots[id];
        slot.cu = id / slots_per_cu;
        slot.simd = slot.cu * m_config.simds_per_cu + (id % slots_per_cu) % m_config.simds_per_cu;
        if (load_next_wave(slot, 0)) schedule(0, id, Phase::kAluReady);
    }
    while (!m_events.empty()) {
        const uint64_t key = m_events.top();
        m_events.pop();
        const uint64_t slot_id = key & ((1ull << kSlotBits) - 1);
        const uint64_t cycle = key >> kSlotBits;
        switch (m_slots[slot_id].phase) {
            case Phase::kAluReady:
                on_alu_ready(slot_id, cycle);
                break;
            case Phase::kIssue:
                on_issue(slot_id, cycle);
                break;
            case Phase::kData:
                on_data(slot_id, cycle);
                break;
        }
    }
    return make_report();
}

TimingReport Simulator::make_report() const {
    TimingReport report = m_report;
    report.user_instructions =
        report.lane_instructions - report.box_instructions - report.triangle_instructions;
    report.unique_lines = m_lines.count();
    for (int level = 0; level < kMemoryLevels; ++level) {
        report.cache[level] = m_caches.stats(static_cast<MemoryLevel>(level));
    }
    report.config = m_config;
    return report;
}

}  // namespace

TimingReport simulate(const InstructionStreams& streams, const TimingConfig& config,
                      std::vector<WaveInstructionRecord>* records) {
    Simulator simulator(streams, config, records);
    return simulator.run();
}

}  // namespace bvhsim::timing
