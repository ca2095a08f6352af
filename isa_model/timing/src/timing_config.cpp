// TimingConfig's JSON form. One table of fields (key, unit, doc, range) drives parsing, range
// checks, the echo in every report and the parameter listing, the way gem5 declares
// Param(default, "description") once.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "bvhsim/timing/timing_config.h"

namespace bvhsim::timing {
namespace {

using json = nlohmann::json;

struct UintField {
    uint64_t* (*ref)(TimingConfig&);
    uint64_t min;
    uint64_t max;
};
struct RealField {
    double* (*ref)(TimingConfig&);
    double min;  // inclusive unless min_exclusive
    bool min_exclusive;
    double max;
};
struct BoolField {
    bool* (*ref)(TimingConfig&);
};
struct DistributionField {
    WaveDistribution* (*ref)(TimingConfig&);
};
struct ScaleField {  // "auto" or a number in (0, kMaxGpuScale]
    double* (*ref)(TimingConfig&);
};
constexpr double kMaxGpuScale = 64.0;

struct Field {
    const char* key;
    const char* unit;
    const char* doc;
    std::variant<UintField, RealField, BoolField, DistributionField, ScaleField> access;
};

// A captureless lambda returning the address of a (possibly nested) member.
#define BVHSIM_TIMING_REF(type, member) [](TimingConfig& c) -> type* { return &c.member; }

constexpr uint64_t kMaxLatency = 1'000'000;  // cycles; keeps every sum far from overflow
constexpr uint64_t kMaxCacheBytes = 1ull << 40;

UintField cache_size(uint64_t* (*ref)(TimingConfig&)) {
    return {ref, 128, kMaxCacheBytes};
}
UintField cache_ways(uint64_t* (*ref)(TimingConfig&)) {
    return {ref, 1, 64};
}
UintField latency(uint64_t* (*ref)(TimingConfig&), uint64_t min = 0) {
    return {ref, min, kMaxLatency};
}

const std::vector<Field>& fields() {
    static const std::vector<Field> table = {
        {"gpu.compute_units", "CUs", "compute units (RX 6800 XT: 72)",
         UintField{BVHSIM_TIMING_REF(uint64_t, compute_units), 1, 4096}},
        {"gpu.clock_ghz", "GHz", "core clock; converts cycles to seconds",
         RealField{BVHSIM_TIMING_REF(double, clock_ghz), 0.0, true, 100.0}},
        {"gpu.cus_per_shader_array", "CUs", "CUs sharing one GL1 (L1)",
         UintField{BVHSIM_TIMING_REF(uint64_t, cus_per_shader_array), 1, 4096}},
        {"gpu.waves_per_cu", "waves", "resident waves per CU whose latencies overlap",
         UintField{BVHSIM_TIMING_REF(uint64_t, waves_per_cu), 1, 64}},
        {"gpu.simds_per_cu", "SIMDs", "SIMD32 units per CU running the waves' ALU work",
         UintField{BVHSIM_TIMING_REF(uint64_t, simds_per_cu), 1, 64}},
        {"gpu.wave_distribution", "",
         "wave to CU mapping: \"dynamic\", \"round_robin\" or \"blocked\"",
         DistributionField{BVHSIM_TIMING_REF(WaveDistribution, wave_distribution)}},
        {"gpu.scale", "", "fraction of the GPU modeled: \"auto\" (sized to the work) or a number",
         ScaleField{BVHSIM_TIMING_REF(double, gpu_scale)}},
        {"shader.alu_cycles_per_iteration", "cycles", "ALU cycles per traversal loop iteration",
         latency(BVHSIM_TIMING_REF(uint64_t, alu_cycles_per_iteration))},
        {"ray_accelerator.box_latency", "cycles", "box node test pipeline latency",
         latency(BVHSIM_TIMING_REF(uint64_t, box_latency_cycles), 1)},
        {"ray_accelerator.triangle_latency", "cycles", "triangle test pipeline latency",
         latency(BVHSIM_TIMING_REF(uint64_t, triangle_latency_cycles), 1)},
        {"ray_accelerator.lod_extra_latency", "cycles",
         "extra box-node pipeline cycles of the LOD test (extended instruction only)",
         latency(BVHSIM_TIMING_REF(uint64_t, lod_extra_latency_cycles))},
        {"memory.line_bytes", "bytes", "cache line size (must be 128)",
         UintField{BVHSIM_TIMING_REF(uint64_t, line_bytes), 128, 128}},
        {"memory.l0_lines_per_cycle", "lines/cycle", "L0 tag lookups per clock per CU",
         UintField{BVHSIM_TIMING_REF(uint64_t, l0_lines_per_cycle), 1, 64}},
        {"memory.l0.size_bytes", "bytes", "L0 vector cache per CU",
         cache_size(BVHSIM_TIMING_REF(uint64_t, l0.size_bytes))},
        {"memory.l0.ways", "ways", "L0 associativity",
         cache_ways(BVHSIM_TIMING_REF(uint64_t, l0.ways))},
        {"memory.l0.latency", "cycles", "L0 hit latency",
         latency(BVHSIM_TIMING_REF(uint64_t, l0.latency_cycles))},
        {"memory.l1.size_bytes", "bytes", "GL1 per shader array",
         cache_size(BVHSIM_TIMING_REF(uint64_t, l1.size_bytes))},
        {"memory.l1.ways", "ways", "GL1 associativity",
         cache_ways(BVHSIM_TIMING_REF(uint64_t, l1.ways))},
        {"memory.l1.latency", "cycles", "GL1 hit latency",
         latency(BVHSIM_TIMING_REF(uint64_t, l1.latency_cycles))},
        {"memory.l2.size_bytes", "bytes", "L2 shared by all CUs",
         cache_size(BVHSIM_TIMING_REF(uint64_t, l2.size_bytes))},
        {"memory.l2.ways", "ways", "L2 associativity",
         cache_ways(BVHSIM_TIMING_REF(uint64_t, l2.ways))},
        {"memory.l2.latency", "cycles", "L2 hit latency",
         latency(BVHSIM_TIMING_REF(uint64_t, l2.latency_cycles))},
        {"memory.infinity_cache.enabled", "", "whether the Infinity Cache is present",
         BoolField{BVHSIM_TIMING_REF(bool, infinity_cache_enabled)}},
        {"memory.infinity_cache.size_bytes", "bytes", "Infinity Cache capacity",
         cache_size(BVHSIM_TIMING_REF(uint64_t, infinity_cache.size_bytes))},
        {"memory.infinity_cache.ways", "ways", "Infinity Cache associativity",
         cache_ways(BVHSIM_TIMING_REF(uint64_t, infinity_cache.ways))},
        {"memory.infinity_cache.latency", "cycles", "Infinity Cache hit latency",
         latency(BVHSIM_TIMING_REF(uint64_t, infinity_cache.latency_cycles))},
        {"memory.dram.latency", "cycles", "DRAM latency",
         latency(BVHSIM_TIMING_REF(uint64_t, dram_latency_cycles))},
        {"memory.dram.bandwidth_gb_per_s", "GB/s", "DRAM bandwidth, 0 = unlimited",
         RealField{BVHSIM_TIMING_REF(double, dram_bandwidth_gb_per_s), 0.0, false, 1.0e6}},
        {"memory.warm_across_dispatches", "",
         "one cache hierarchy for all dispatches of a frame (false: cold per dispatch)",
         BoolField{BVHSIM_TIMING_REF(bool, warm_across_dispatches)}},
    };
    return table;
}

#undef BVHSIM_TIMING_REF

[[noreturn]] void fail(const std::string& message) {
    throw std::invalid_argument("timing config: " + message);
}

json scale_json(double scale) {
    return scale == kGpuScaleAuto ? json("auto") : json(scale);
}

void check_scale(const Field& field, double value) {
    if (value == kGpuScaleAuto) return;
    if (!std::isfinite(value) || !(value > 0.0) || value > kMaxGpuScale) {
        fail("'" + std::string(field.key) + "' must be \"auto\" or a number > 0 and <= " +
             json(kMaxGpuScale).dump() + ", got " + json(value).dump());
    }
}

void check_uint(const Field& field, const UintField& access, uint64_t value) {
    if (value < access.min || value > access.max) {
        fail("'" + std::string(field.key) + "' must be in [" + std::to_string(access.min) + ", " +
             std::to_string(access.max) + "], got " + std::to_string(value));
    }
}

void check_real(const Field& field, const RealField& access, double value) {
    const bool below = access.min_exclusive ? !(value > access.min) : !(value >= access.min);
    if (!std::isfinite(value) || below || value > access.max) {
        fail("'" + std::string(field.key) + "' must be a finite number " +
             (access.min_exclusive ? "> " : ">= ") + json(access.min).dump() +
             " and <= " + json(access.max).dump() + ", got " + json(value).dump());
    }
}

uint64_t parse_uint(const Field& field, const json& value) {
    if (!value.is_number_unsigned()) {
        fail("'" + std::string(field.key) + "' must be a non-negative integer, got " +
             value.dump());
    }
    return value.get<uint64_t>();
}

// Reads one leaf into `config`, with its type and range checked.
void assign(const Field& field, const json& value, TimingConfig& config) {
    const std::string key = field.key;
    if (const auto* u = std::get_if<UintField>(&field.access)) {
        const uint64_t parsed = parse_uint(field, value);
        check_uint(field, *u, parsed);
        *u->ref(config) = parsed;
    } else if (const auto* r = std::get_if<RealField>(&field.access)) {
        if (!value.is_number()) fail("'" + key + "' must be a number, got " + value.dump());
        check_real(field, *r, value.get<double>());
        *r->ref(config) = value.get<double>();
    } else if (const auto* b = std::get_if<BoolField>(&field.access)) {
        if (!value.is_boolean()) fail("'" + key + "' must be true or false, got " + value.dump());
        *b->ref(config) = value.get<bool>();
    } else if (const auto* g = std::get_if<ScaleField>(&field.access)) {
        if (value == json("auto")) {
            *g->ref(config) = kGpuScaleAuto;
            return;
        }
        if (!value.is_number() || value.get<double>() == kGpuScaleAuto) {
            fail("'" + key + "' must be \"auto\" or a number > 0, got " + value.dump());
        }
        check_scale(field, value.get<double>());
        *g->ref(config) = value.get<double>();
    } else {
        const auto& d = std::get<DistributionField>(field.access);
        const auto distribution =
            parse_wave_distribution(value.is_string() ? value.get<std::string>() : "");
        if (!distribution) {
            fail("'" + key + "' must be \"dynamic\", \"round_robin\" or \"blocked\", got " +
                 value.dump());
        }
        *d.ref(config) = *distribution;
    }
}

json field_value(const Field& field, TimingConfig& config) {
    if (const auto* u = std::get_if<UintField>(&field.access)) return *u->ref(config);
    if (const auto* r = std::get_if<RealField>(&field.access)) return *r->ref(config);
    if (const auto* b = std::get_if<BoolField>(&field.access)) return *b->ref(config);
    if (const auto* g = std::get_if<ScaleField>(&field.access)) return scale_json(*g->ref(config));
    return wave_distribution_name(*std::get<DistributionField>(field.access).ref(config));
}

json::json_pointer pointer_of(const std::string& dotted_key) {
    std::string path = "/" + dotted_key;
    for (char& c : path) {
        if (c == '.') c = '/';
    }
    return json::json_pointer(path);
}

struct KeyIndex {
    std::map<std::string, const Field*> leaves;
    std::set<std::string> groups;  // every proper prefix of a leaf key ("memory", "memory.l0")
};

const KeyIndex& key_index() {
    static const KeyIndex index = [] {
        KeyIndex built;
        for (const Field& field : fields()) {
            const std::string key = field.key;
            built.leaves[key] = &field;
            for (size_t dot = key.find('.'); dot != std::string::npos;
                 dot = key.find('.', dot + 1)) {
                built.groups.insert(key.substr(0, dot));
            }
        }
        return built;
    }();
    return index;
}

void apply_object(const json& object, const std::string& prefix, TimingConfig& config) {
    const KeyIndex& index = key_index();
    for (const auto& [name, value] : object.items()) {
        const std::string key = prefix.empty() ? name : prefix + "." + name;
        if (const auto leaf = index.leaves.find(key); leaf != index.leaves.end()) {
            assign(*leaf->second, value, config);
        } else if (index.groups.count(key) != 0) {
            if (!value.is_object()) fail("'" + key + "' must be an object, got " + value.dump());
            apply_object(value, key, config);
        } else {
            fail("unknown key '" + key + "'");
        }
    }
}

// Cache geometry: a whole number of sets, a power of two (the set index is the low line bits).
void check_cache_geometry(const char* name, const CacheLevelConfig& level, uint64_t line_bytes) {
    const uint64_t set_bytes = line_bytes * level.ways;
    const uint64_t sets = level.size_bytes / set_bytes;
    if (level.size_bytes % set_bytes != 0 || sets == 0 || (sets & (sets - 1)) != 0) {
        fail("'" + std::string(name) +
             "': size_bytes / (line_bytes * ways) = " + std::to_string(level.size_bytes) + " / " +
             std::to_string(set_bytes) + " must be a whole power-of-two number of sets");
    }
}

}  // namespace

namespace {
// The names of the wave distributions, in the enum's order.
constexpr const char* kDistributionNames[] = {"round_robin", "blocked", "dynamic"};
}  // namespace

const char* wave_distribution_name(WaveDistribution distribution) {
    return kDistributionNames[static_cast<int>(distribution)];
}

std::optional<WaveDistribution> parse_wave_distribution(const std::string& name) {
    for (int d = 0; d < 3; ++d)
        if (name == kDistributionNames[d]) return static_cast<WaveDistribution>(d);
    return std::nullopt;
}

TimingConfig TimingConfig::from_json(const json& json_config) {
    if (!json_config.is_object()) fail("the configuration must be a JSON object");
    TimingConfig config;
    apply_object(json_config, "", config);
    config.validate();
    return config;
}

json TimingConfig::to_json() const {
    TimingConfig copy = *this;  // the field table hands out mutable references
    json out = json::object();
    for (const Field& field : fields()) out[pointer_of(field.key)] = field_value(field, copy);
    return out;
}

void TimingConfig::validate() const {
    TimingConfig copy = *this;
    for (const Field& field : fields()) {
        if (const auto* u = std::get_if<UintField>(&field.access)) {
            check_uint(field, *u, *u->ref(copy));
        } else if (const auto* r = std::get_if<RealField>(&field.access)) {
            check_real(field, *r, *r->ref(copy));
        } else if (const auto* g = std::get_if<ScaleField>(&field.access)) {
            check_scale(field, *g->ref(copy));
        }
    }
    check_cache_geometry("memory.l0", l0, line_bytes);
    check_cache_geometry("memory.l1", l1, line_bytes);
    check_cache_geometry("memory.l2", l2, line_bytes);
    if (infinity_cache_enabled) {
        check_cache_geometry("memory.infinity_cache", infinity_cache, line_bytes);
    }
}

ScaledGpu scale_gpu(const TimingConfig& config, uint64_t reference_rays) {
    ScaledGpu gpu;
    gpu.scale = config.gpu_scale;
    if (gpu.scale == kGpuScaleAuto) {
        gpu.scale = std::min(
            1.0, static_cast<double>(reference_rays) / static_cast<double>(kReferenceFrameRays));
    }
    const double units = std::round(static_cast<double>(config.compute_units) * gpu.scale);
    gpu.compute_units = std::max<uint64_t>(1, static_cast<uint64_t>(units));
    gpu.shader_arrays =
        (gpu.compute_units + config.cus_per_shader_array - 1) / config.cus_per_shader_array;
    // Each CU keeps the bandwidth share it has on the full GPU.
    gpu.dram_bandwidth_gb_per_s = config.dram_bandwidth_gb_per_s *
                                  static_cast<double>(gpu.compute_units) /
                                  static_cast<double>(config.compute_units);
    return gpu;
}

TimingConfig scaled_machine(const TimingConfig& config, const ScaledGpu& gpu) {
    TimingConfig machine = config;
    machine.compute_units = gpu.compute_units;
    machine.dram_bandwidth_gb_per_s = gpu.dram_bandwidth_gb_per_s;
    machine.gpu_scale = 1.0;
    return machine;
}

std::vector<ParameterInfo> timing_parameters() {
    TimingConfig defaults;
    std::vector<ParameterInfo> out;
    for (const Field& field : fields()) {
        out.push_back({field.key, field.unit, field.doc, field_value(field, defaults).dump()});
    }
    return out;
}

}  // namespace bvhsim::timing
