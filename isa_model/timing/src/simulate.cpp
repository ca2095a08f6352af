// The event loop of the timing model (simulate.h; the model in a page: ../README.md).
//
// Each resident wave slot is a small state machine with exactly one pending event:
//   ALU_READY -> (its SIMD free) ALU work -> ISSUE -> (L0 port free) line lookups -> DATA
//   -> (ray accelerator free) RA operations -> ALU_READY of the next iteration, or the wave ends
//   and the slot takes the CU's next wave.
// Events are processed in (cycle, slot) order (slot_event_queue.h), so every shared resource (SIMD,
// L0 port, RA, the caches, DRAM) sees its requests in time order and the run is deterministic.
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "cache_access.h"
#include "simulator.h"

namespace bvhsim::timing {

using detail::ComputeUnit;
using detail::kLineShift;
using detail::kMaxCycle;
using detail::kNodeSlotBytes;
using detail::kSlotBits;
using detail::Phase;
using detail::WaveSlot;

namespace {
const TimingConfig& validated(const TimingConfig& config) {
    config.validate();
    return config;
}
}  // namespace

Simulator::Simulator(const TimingConfig& config, uint64_t reference_rays,
                     std::vector<WaveInstructionRecord>* records)
    : m_config(config),
      m_gpu(scale_gpu(validated(config), reference_rays)),
      m_machine(scaled_machine(config, m_gpu)),
      m_records(records),
      m_caches(m_machine),
      m_default_ways(m_caches.all_ways(4, 16)) {
    if (m_machine.compute_units * m_machine.waves_per_cu >= (1ull << kSlotBits)) {
        throw std::invalid_argument("timing config: too many wave slots");
    }
    const uint64_t slots_per_cu = m_machine.waves_per_cu;
    const uint64_t cus = m_machine.compute_units;
    m_slots.assign(cus * slots_per_cu, WaveSlot{});
    m_slot_lines.assign(m_slots.size() * kSlotLines, 0);
    m_simd_free.assign(cus * m_machine.simds_per_cu, 0);
    m_cus.assign(cus, ComputeUnit{});
    m_events = SlotEventQueue(m_slots.size());
    for (uint64_t id = 0; id < m_slots.size(); ++id) {
        WaveSlot& slot = m_slots[id];
        slot.cu = static_cast<uint32_t>(id / slots_per_cu);
        const uint64_t index = id % slots_per_cu;
        slot.simd = static_cast<uint32_t>(slot.cu * m_machine.simds_per_cu +
                                          index % m_machine.simds_per_cu);
        // The first waves go out as round_robin hands them: wave w to slot w / CUs of CU
        // w % CUs, so that a dispatch smaller than the GPU spreads over every CU.
        slot.initial_wave = index * cus + slot.cu;
    }
    m_frame.gpu = m_gpu;
    m_frame.config = reference_config();
    m_frame.dispatches = 0;
}

namespace {
uint64_t waves_of(uint64_t rays) {
    return (rays + kWaveSize - 1) / kWaveSize;
}
}  // namespace

void Simulator::begin_dispatch(bool lod, uint64_t base_address) {
    if (m_open) throw std::logic_error("timing model: a dispatch is already open");
    if (!m_have_origin) {
        m_have_origin = true;
        m_base_address = base_address;
        m_first_line = base_address >> kLineShift;
    } else if (base_address != m_base_address) {
        throw std::invalid_argument(
            "timing model: the dispatches of a frame must share "
            "base_address");
    }
    if (!m_config.warm_across_dispatches && m_frame.dispatches > 0) {
        m_caches = CacheHierarchy(m_machine);
    }
    for (int level = 0; level < kMemoryLevels; ++level) {
        m_cache_at_start[level] = m_caches.stats(static_cast<MemoryLevel>(level));
    }
    m_open = true;
    m_ended = false;
    m_lod = lod;
    for (uint32_t type = 0; type < m_latency.size(); ++type)
        m_latency[type] = type == kRangeReadType ? 0 : pipeline_latency(type);
    m_start = m_frame_end;
    m_rays = 0;
    m_next_wave = m_slots.size();
    m_initial_left = m_slots.size();
    m_first_pending = 0;
    m_offsets.assign(1, 0);
    m_pointers.clear();
    m_pointer_base = 0;
    m_lines.clear();
    m_report = TimingReport{};
    m_report.lod = lod;
    m_report.gpu = m_gpu;
    for (uint64_t id = 0; id < m_slots.size(); ++id) {
        m_slots[id].first = true;
        if (dynamic()) schedule(m_start, id, Phase::kNeedWave);
    }
}

void Simulator::append(std::span<const uint64_t> offsets, std::span<const uint32_t> pointers) {
    if (!m_open) throw std::logic_error("timing model: append without begin_dispatch");
    if (offsets.empty()) throw std::invalid_argument("instruction streams: offsets is empty");
    const uint64_t first = offsets.front();
    for (size_t i = 1; i < offsets.size(); ++i) {
        if (offsets[i] < offsets[i - 1]) {
            throw std::invalid_argument("instruction streams: offsets decrease at ray " +
                                        std::to_string(i - 1));
        }
    }
    if (offsets.back() - first != pointers.size()) {
        throw std::invalid_argument("instruction streams: offsets.back() != node_pointers.size()");
    }
    // The byte offset grows with the pointer: the largest pointer has the last address.
    uint32_t largest = 0;
    for (uint32_t pointer : pointers) largest = std::max(largest, pointer);
    if (!pointers.empty() &&
        m_base_address > ~uint64_t{0} - bvh_node_byte_offset(largest) - 2 * kNodeSlotBytes) {
        throw std::invalid_argument("instruction streams: address overflows 64 bits");
    }
    if (!pointers.empty()) {  // the bitmaps of lines touched hold the streams' last line
        const uint64_t last_byte =
            m_base_address + bvh_node_byte_offset(largest) + 2 * kNodeSlotBytes - 1;
        const auto last_line = static_cast<uint32_t>((last_byte >> kLineShift) - m_first_line);
        m_lines.reserve(last_line);
        m_frame_lines.reserve(last_line);
    }
    const uint64_t incoming_base = m_pointer_base + m_pointers.size();
    const uint64_t shift = incoming_base - first;
    for (size_t i = 1; i < offsets.size(); ++i) m_offsets.push_back(offsets[i] + shift);
    m_rays += offsets.size() - 1;
    if (!dynamic()) {  // nothing runs before the dispatch ends: keep every stream
        m_pointers.insert(m_pointers.end(), pointers.begin(), pointers.end());
        return;
    }
    // The waves that can start now read the new streams where they are; only the rays still
    // waiting for a wave afterwards are copied.
    m_incoming = pointers.data();
    m_incoming_base = incoming_base;
    run_events();
    m_incoming = nullptr;
    keep_pending(pointers);
}

// After run_events on appended `pointers` (read in place): stores those still needed. Below
// the next wave every ray is loaded once every slot has taken its first wave (dynamic
// dispatch loads waves in order after that); until then every ray is kept.
void Simulator::keep_pending(std::span<const uint32_t> pointers) {
    const uint64_t needed =
        m_initial_left != 0 ? m_first_pending : std::min(m_next_wave * kWaveSize, m_rays);
    const uint64_t needed_offset = m_offsets[needed - m_first_pending];
    if (needed_offset < m_incoming_base) {  // stored rays still wait: keep them all in order
        m_pointers.insert(m_pointers.end(), pointers.begin(), pointers.end());
        drop_consumed_rays();
        return;
    }
    m_pointers.assign(pointers.begin() + static_cast<ptrdiff_t>(needed_offset - m_incoming_base),
                      pointers.end());
    m_pointer_base = needed_offset;
    m_offsets.erase(m_offsets.begin(),
                    m_offsets.begin() + static_cast<ptrdiff_t>(needed - m_first_pending));
    m_first_pending = needed;
}

// Streams are ray-major; waves take 32 consecutive rays. See WaveDistribution.
void Simulator::assign_static_waves(uint64_t waves) {
    const uint64_t cus = m_machine.compute_units;
    const uint64_t block = (waves + cus - 1) / cus;
    for (uint64_t cu = 0; cu < cus; ++cu) {
        ComputeUnit& unit = m_cus[cu];
        if (m_config.wave_distribution == WaveDistribution::kRoundRobin) {
            unit.next_wave = cu;
            unit.step = cus;
            unit.end = waves;
        } else {
            unit.next_wave = std::min(cu * block, waves);
            unit.step = 1;
            unit.end = std::min(unit.next_wave + block, waves);
        }
    }
}

bool Simulator::wave_available(uint64_t wave) const {
    return m_ended ? wave < waves_of(m_rays) : (wave + 1) * kWaveSize <= m_rays;
}

uint64_t Simulator::wanted_wave(const WaveSlot& slot) const {
    if (!dynamic()) return m_cus[slot.cu].next_wave;
    return slot.first ? slot.initial_wave : m_next_wave;
}

// Events in (cycle, slot) order; a slot that wants a wave not appended yet stops the loop
// (nothing after it may run before it has its wave) until more rays come or the dispatch ends.
// Compiled once per host vector width (BVHSIM_TIMING_HOT_PATH, simulator.h).
BVHSIM_TIMING_HOT_PATH void Simulator::run_events() {
    while (!m_events.empty()) {
        const uint64_t key = m_events.top();
        const uint64_t slot_id = key & ((1ull << kSlotBits) - 1);
        const uint64_t cycle = key >> kSlotBits;
        WaveSlot& slot = m_slots[slot_id];
        if (slot.phase == Phase::kNeedWave && !m_ended && !wave_available(wanted_wave(slot))) {
            break;
        }
        m_rescheduled = false;  // the handler's schedule() replaces this key in place
        switch (slot.phase) {
            case Phase::kNeedWave:
                on_need_wave(slot_id, cycle);
                break;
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
        if (!m_rescheduled) m_events.set(slot_id, SlotEventQueue::kNone);
    }
}

// Dynamic dispatch loads waves in order once the initial fill is done: the rays below the next
// wave are no longer needed.
void Simulator::drop_consumed_rays() {
    if (!dynamic() || m_initial_left != 0) return;
    const uint64_t needed = std::min(m_next_wave * kWaveSize, m_rays);
    const uint64_t drop = needed - m_first_pending;
    if (drop == 0 || drop * 2 < m_offsets.size()) return;
    const uint64_t pointer_drop = m_offsets[drop] - m_pointer_base;
    m_pointers.erase(m_pointers.begin(), m_pointers.begin() + static_cast<ptrdiff_t>(pointer_drop));
    m_pointer_base += pointer_drop;
    m_offsets.erase(m_offsets.begin(), m_offsets.begin() + static_cast<ptrdiff_t>(drop));
    m_first_pending += drop;
}

void Simulator::on_need_wave(uint64_t slot_id, uint64_t cycle) {
    WaveSlot& slot = m_slots[slot_id];
    const uint64_t wave = wanted_wave(slot);
    if (slot.first) {
        slot.first = false;
        if (dynamic()) --m_initial_left;
    }
    const bool exists = dynamic() ? wave_available(wave) : wave < m_cus[slot.cu].end;
    if (!exists) {  // the dispatch has ended without this wave
        return;
    }
    if (dynamic()) {
        if (wave == m_next_wave) ++m_next_wave;
    } else {
        m_cus[slot.cu].next_wave += m_cus[slot.cu].step;
    }
    apply_warm_blocks((wave + 1) * kWaveSize, cycle);
    slot.wave = wave;
    slot.wave_start = cycle;
    slot.iteration = 0;
    transpose_wave(slot);
    on_alu_ready(slot_id, cycle);
}

void Simulator::transpose_wave(WaveSlot& slot) {
    const uint64_t first_ray = slot.wave * kWaveSize;
    const uint64_t lanes = std::min<uint64_t>(kWaveSize, m_rays - first_ray);
    const uint64_t* offsets = m_offsets.data() + (first_ray - m_first_pending);
    slot.iterations = 0;
    for (uint64_t lane = 0; lane < lanes; ++lane) {
        slot.iterations = std::max(slot.iterations, offsets[lane + 1] - offsets[lane]);
    }
    slot.pointers.resize(offsets[lanes] - offsets[0]);
    // Row k holds the lanes whose stream is longer than k: count the streams of each length,
    // then row k's size is the number of lanes still going at k.
    m_row_cursor.assign(slot.iterations + 1, 0);
    for (uint64_t lane = 0; lane < lanes; ++lane) ++m_row_cursor[offsets[lane + 1] - offsets[lane]];
    slot.row_sizes.resize(slot.iterations);
    uint64_t still_going = 0, written = 0;
    for (uint64_t k = slot.iterations; k-- > 0;) {  // sizes from the longest stream down
        still_going += m_row_cursor[k + 1];
        slot.row_sizes[k] = static_cast<uint8_t>(still_going);
    }
    for (uint64_t k = 0; k < slot.iterations; ++k) {  // m_row_cursor[k]: row k's next entry
        m_row_cursor[k] = written;
        written += slot.row_sizes[k];
    }
    slot.row_start = 0;
    slot.row_size = slot.iterations > 0 ? slot.row_sizes[0] : 0;
    // Each lane in lane order appends its k-th pointer to row k: rows keep lane order.
    for (uint64_t lane = 0; lane < lanes; ++lane) {
        const uint32_t* stream = stream_at(offsets[lane]);
        const uint64_t length = offsets[lane + 1] - offsets[lane];
        for (uint64_t k = 0; k < length; ++k) slot.pointers[m_row_cursor[k]++] = stream[k];
    }
}

void Simulator::schedule(uint64_t cycle, uint64_t slot_id, Phase phase) {
    if (cycle > kMaxCycle) throw std::overflow_error("timing model: cycle count overflow");
    m_slots[slot_id].phase = phase;
    m_events.set(slot_id, cycle << kSlotBits | slot_id);
    m_rescheduled = true;
}

// The wave's previous result is back (or the wave just started): run the loop's ALU work on
// the wave's SIMD, or end the wave when no lane has an instruction left.
void Simulator::on_alu_ready(uint64_t slot_id, uint64_t cycle) {
    WaveSlot& slot = m_slots[slot_id];
    if (slot.iteration == slot.iterations) {
        m_report.wave_cycles += cycle - slot.wave_start;
        m_report.total_cycles = std::max(m_report.total_cycles, cycle - m_start);
        schedule(cycle, slot_id, Phase::kNeedWave);
        return;
    }
    uint64_t& simd_free = m_simd_free[slot.simd];
    const uint64_t alu_start = std::max(cycle, simd_free);
    simd_free = alu_start + m_machine.alu_cycles_per_iteration;
    slot.current = WaveInstructionRecord{};
    slot.current.alu_ready = cycle;
    slot.current.alu_start = alu_start;
    slot.current.issue = simd_free;
    schedule(simd_free, slot_id, Phase::kIssue);
    prepare_iteration(slot_id);
}

uint64_t Simulator::pipeline_latency(uint32_t type) const {
    if (bvh_is_triangle_type(type)) return m_machine.triangle_latency_cycles;
    // MODEL: user node 6 is fetched and takes a box-latency operation; the traversal of
    // docs/traversal.md §1 never issues it (7 is a range read: no operation).
    const bool lod_box = m_lod && bvh_is_box_type(type);
    return m_machine.box_latency_cycles + (lod_box ? m_machine.lod_extra_latency_cycles : 0);
}

// The default geometry (L0 4 ways, GL1, L2 and Infinity Cache 16: timing_config.h) takes the
// lookups whose set arithmetic is constant; any other the general ones.
void Simulator::fetch_lines(WaveSlot& slot, const uint32_t* lines, uint64_t count) {
    if (m_default_ways) {
        fetch_lines_with<4, 16>(slot, lines, count);
    } else {
        fetch_lines_with<0, 0>(slot, lines, count);
    }
}

// Looks the lines up, one L0 port slot each, and records when the last one arrives.
template <uint32_t kL0Ways, uint32_t kOuterWays>
void Simulator::fetch_lines_with(WaveSlot& slot, const uint32_t* lines, uint64_t count) {
    ComputeUnit& unit = m_cus[slot.cu];
    WaveInstructionRecord& record = slot.current;
    record.lookup_start = std::max(record.issue, unit.l0_free);
    const uint64_t per_cycle = m_machine.l0_lines_per_cycle;
    uint64_t cycle = record.lookup_start;
    uint64_t in_this_cycle = 0;  // lookups so far in `cycle` (no division per line)
    for (uint64_t j = 0; j < count; ++j) {
        if (in_this_cycle == per_cycle) {
            ++cycle;
            in_this_cycle = 0;
        }
        ++in_this_cycle;
        const LineAccess access =
            m_caches.access_inline<kL0Ways, kOuterWays>(slot.cu, lines[j], cycle);
        m_lines.insert_reserved(lines[j]);
        m_frame_lines.insert_reserved(lines[j]);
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
    slot.current.wave = slot.wave;
    slot.current.cu = slot.cu;
    slot.current.iteration = slot.iteration;
    slot.current.active_lanes = slot.active;
    slot.current.issue = cycle;
    fetch_lines(slot, slot_lines(slot_id), slot.line_count);
    prefetch_row(slot);
    m_report.lane_instructions += slot.ra_ops;
    m_report.range_reads += slot.active - slot.ra_ops;
    ++m_report.wave_instructions;
    schedule(slot.current.data_ready, slot_id, Phase::kData);
}

// All node data is back: the ray accelerator takes one operation per active lane and cycle.
void Simulator::on_data(uint64_t slot_id, uint64_t cycle) {
    WaveSlot& slot = m_slots[slot_id];
    WaveInstructionRecord& record = slot.current;
    ComputeUnit& unit = m_cus[slot.cu];
    // An iteration of range reads only needs no RA: its result is the data.
    record.ra_start = slot.ra_ops == 0 ? cycle : std::max(cycle, unit.ra_free);
    if (slot.ra_ops > 0) unit.ra_free = record.ra_start + slot.ra_ops;
    record.done = record.ra_start + slot.ra_tail;
    m_report.ra_busy_cycles += slot.ra_ops;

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

void Simulator::book_cache_stats() {
    for (int level = 0; level < kMemoryLevels; ++level) {
        const CacheLevelStats& now = m_caches.stats(static_cast<MemoryLevel>(level));
        const CacheLevelStats& before = m_cache_at_start[level];
        m_report.cache[level] = {now.hits - before.hits, now.merged - before.merged,
                                 now.misses - before.misses};
    }
}

TimingReport Simulator::end_dispatch() {
    if (!m_open) throw std::logic_error("timing model: end_dispatch without begin_dispatch");
    m_ended = true;
    if (!dynamic()) {
        assign_static_waves(waves_of(m_rays));
        for (uint64_t id = 0; id < m_slots.size(); ++id) schedule(m_start, id, Phase::kNeedWave);
    }
    run_events();
    apply_warm_blocks(~uint64_t{0}, m_start + m_report.total_cycles);
    m_open = false;
    m_report.rays = m_rays;
    m_report.waves = waves_of(m_rays);
    m_report.user_instructions =
        m_report.lane_instructions - m_report.box_instructions - m_report.triangle_instructions;
    m_report.unique_lines = m_lines.count();
    book_cache_stats();
    m_report.config = reference_config();
    m_frame_end = m_start + m_report.total_cycles;
    m_frame.add(m_report);
    m_frame.unique_lines = m_frame_lines.count();
    m_offsets.assign(1, 0);
    m_pointers = {};
    return m_report;
}

}  // namespace bvhsim::timing
