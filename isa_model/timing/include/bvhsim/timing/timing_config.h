// The timing model's parameters (isa_model/timing/README.md). Every parameter has a default, a unit
// and a source; the defaults are RDNA2-like (Radeon RX 6800 XT, Navi21), and each cites a tag
// ("R3.1", "R3.2", "R6", ...) of the table "Sources of the defaults" in
// isa_model/timing/README.md.
// [D] documented by the source, [I] inferred from it, [A] an assumption of this model.
// The JSON form (isa_model/timing/rdna2_default.json) uses the keys named in each comment.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace bvhsim::timing {

/// Lanes per wave: RDNA2 runs the traversal shader in wave32 (R3.1 [D]). Fixed.
inline constexpr uint64_t kWaveSize = 32;

/// How waves are spread over the compute units (waves are numbered by ray: ray i in wave i/32).
enum class WaveDistribution {
    kRoundRobin,  ///< "round_robin": wave w runs on CU w % compute_units
    kBlocked,     ///< "blocked": CU c runs the c-th contiguous block of ceil(waves / CUs) waves
    /// "dynamic" (the default): the first waves fill the slots as round_robin does, then each
    /// wave goes to the first resident slot that frees up on any CU (ties: lower CU, then lower
    /// slot), as the hardware's workgroup dispatcher hands waves to whichever CU has room.
    kDynamic,
};

/// The distribution's name in the configuration and the reports ("round_robin", "blocked",
/// "dynamic").
const char* wave_distribution_name(WaveDistribution distribution);
/// The distribution of that name; nullopt for any other text.
std::optional<WaveDistribution> parse_wave_distribution(const std::string& name);

/// `gpu.scale` meaning "size the GPU to the work" (see TimingConfig::gpu_scale).
inline constexpr double kGpuScaleAuto = 0.0;
/// Rays of the reference frame of gpu.scale "auto": one ray per pixel of a 1920x1080 frame.
inline constexpr uint64_t kReferenceFrameRays = 1920ull * 1080ull;

/// One level of the set-associative, LRU, allocate-on-miss cache hierarchy.
struct CacheLevelConfig {
    /// Capacity in bytes ("size_bytes"). size / (line_bytes * ways) must be a power of two.
    uint64_t size_bytes = 0;
    /// Associativity ("ways"), 1..64.
    uint64_t ways = 1;
    /// Load-to-use latency of a hit in this level, in core clocks, counted from the cycle the
    /// line is looked up in L0 ("latency"). Pointer-chase latency of R3.2.
    uint64_t latency_cycles = 0;

    bool operator==(const CacheLevelConfig&) const = default;
};

struct TimingConfig {
    // --- gpu ---------------------------------------------------------------------------------
    /// Compute units ("gpu.compute_units"). Default 72: RX 6800 XT (R3.2 [D]).
    uint64_t compute_units = 72;
    /// Core (shader) clock in GHz ("gpu.clock_ghz"); converts cycles to seconds. Default 2.25:
    /// the 6800 XT boost clock (R3.2 [D]).
    double clock_ghz = 2.25;
    /// CUs sharing one GL1 ("gpu.cus_per_shader_array"). Default 9: Navi21 has 8 shader arrays,
    /// 72 of its 80 CUs are enabled on the 6800 XT, 9 per array on average [I].
    uint64_t cus_per_shader_array = 9;
    /// Resident waves per CU whose latencies overlap ("gpu.waves_per_cu"), 1..64. Default 16:
    /// 8 per SIMD, the occupancy of a ~128-VGPR traversal shader (16 waves per SIMD at most,
    /// R3.1 [D]; the VGPR count is [A]).
    uint64_t waves_per_cu = 16;
    /// SIMD32 units per CU that run the waves' ALU work ("gpu.simds_per_cu"); resident wave
    /// slot s uses SIMD s % simds_per_cu. Default 2: an RDNA2 CU (R3.1 [D]).
    uint64_t simds_per_cu = 2;
    /// Wave to CU mapping ("gpu.wave_distribution": "dynamic", "round_robin" or "blocked").
    /// Default dynamic: the dispatcher gives work to whichever CU has a free slot [A].
    WaveDistribution wave_distribution = WaveDistribution::kDynamic;
    /// Fraction of the GPU modeled ("gpu.scale": "auto" or a number in (0, 64]). Scales
    /// compute_units (at least 1; shader arrays follow from cus_per_shader_array) and the DRAM
    /// bandwidth by the same CU ratio; cache capacities, latencies and per-CU resources stay.
    /// "auto" (kGpuScaleAuto, the default): reference rays / kReferenceFrameRays, at most 1, so a
    /// dispatch fills the model as a 1920x1080 frame of the same pass fills the full GPU (see
    /// isa_model/timing/README.md, "GPU scale"). Under the density rule ("Ray density") the
    /// callers set it to the timed bands' share of their frame before the model sees it.
    double gpu_scale = kGpuScaleAuto;

    // --- shader ------------------------------------------------------------------------------
    /// ALU cycles of one traversal loop iteration on its SIMD, before the instruction issues:
    /// stack pop/push, compares, branch ("shader.alu_cycles_per_iteration"). Default 24: about
    /// two dozen VALU/SALU instructions in Listing 1's loop body at one per clock [A].
    uint64_t alu_cycles_per_iteration = 24;

    // --- ray accelerator (one per CU: 1 box node or 1 triangle per clock, R3.1 [D]) ----------
    /// Pipeline latency of a box node test, cycles ("ray_accelerator.box_latency"), >= 1.
    /// Default 8: Vulkan-Sim's INTERNAL_NODE latency (R1.4 [D]; Arches uses 3, R2).
    uint64_t box_latency_cycles = 8;
    /// Pipeline latency of a triangle test, cycles ("ray_accelerator.triangle_latency"), >= 1.
    /// Default 22: Arches' triangle pipeline (R2 [D]; Vulkan-Sim uses 8, R1.4).
    uint64_t triangle_latency_cycles = 22;
    /// Extra pipeline cycles of the LOD test on a box node, added only when the streams use the
    /// extended instruction ("ray_accelerator.lod_extra_latency"). Default 2 (R6: +1-2 [I]).
    uint64_t lod_extra_latency_cycles = 2;

    // --- memory ------------------------------------------------------------------------------
    /// Cache line size in bytes ("memory.line_bytes"); must be 128 (R3.2 [D]).
    uint64_t line_bytes = 128;
    /// L0 tag lookups per clock per CU ("memory.l0_lines_per_cycle"), >= 1: the unique lines of
    /// one wave instruction are looked up this many per cycle. Default 1 (128 B/clk) [A].
    uint64_t l0_lines_per_cycle = 1;
    /// L0 vector cache, one per CU ("memory.l0.*"): 16 KiB (R3.2 [D]), 4 ways [A], 68 cycles
    /// (~30 ns, R3.2 [I]).
    CacheLevelConfig l0{16 * 1024, 4, 68};
    /// GL1, one per shader array ("memory.l1.*"): 128 KiB (R3.2 [D]), 16 ways [A], 120 cycles
    /// (R3.2 [I]).
    CacheLevelConfig l1{128 * 1024, 16, 120};
    /// L2, shared by all CUs ("memory.l2.*"): 4 MiB (R3.2 [D]), 16 ways [A], 215 cycles
    /// (L0 + 66 ns, R3.2 [I]).
    CacheLevelConfig l2{4 * 1024 * 1024, 16, 215};
    /// Whether the Infinity Cache sits between L2 and DRAM ("memory.infinity_cache.enabled").
    bool infinity_cache_enabled = true;
    /// Infinity Cache ("memory.infinity_cache.*"): 128 MiB (R3.2 [D]), 16 ways [A], 260 cycles
    /// (L2 + 20 ns, R3.2 [I]).
    CacheLevelConfig infinity_cache{128ull * 1024 * 1024, 16, 260};
    /// DRAM latency, cycles ("memory.dram.latency"). Default 560 (~250 ns, R3.2 [D/I]).
    uint64_t dram_latency_cycles = 560;
    /// DRAM bandwidth in GB/s (10^9 bytes) ("memory.dram.bandwidth_gb_per_s"); 0 = unlimited.
    /// DRAM serves one line per line_bytes / bandwidth, in request order. Default 512: 256-bit
    /// GDDR6 at 16 Gbps (R3.2 [D]).
    double dram_bandwidth_gb_per_s = 512.0;
    /// Whether one cache hierarchy stays warm across the dispatches of a frame
    /// ("memory.warm_across_dispatches"). Default true, as the hardware keeps its caches
    /// between back-to-back dispatches; false empties every cache at each dispatch.
    bool warm_across_dispatches = true;

    /// Parses a (possibly partial) configuration: missing keys keep their defaults. Throws
    /// std::invalid_argument naming the key for an unknown key, a wrong type or an impossible
    /// value (see validate()).
    static TimingConfig from_json(const nlohmann::json& json);
    /// The resolved configuration, every key, in the form from_json reads.
    nlohmann::json to_json() const;
    /// Throws std::invalid_argument naming the first impossible value: 0 CUs, sets not a
    /// power of two, line size not 128, a pipeline latency of 0, a non-finite clock, ...
    void validate() const;

    bool operator==(const TimingConfig&) const = default;
};

/// The machine a configuration models once its gpu.scale is applied.
struct ScaledGpu {
    double scale = 1.0;          ///< the resolved gpu.scale
    uint64_t compute_units = 0;  ///< max(1, round(compute_units * scale))
    uint64_t shader_arrays = 0;  ///< ceil(compute_units / cus_per_shader_array)
    double dram_bandwidth_gb_per_s =
        0.0;  ///< full bandwidth * scaled CUs / full CUs (0: unlimited)
};

/// Resolves gpu.scale: "auto" is min(1, reference_rays / kReferenceFrameRays), where
/// reference_rays is the frame's rays per pass at one ray per pixel sample (the renderers pass
/// width * height * spp; one-batch callers pass the batch's rays).
ScaledGpu scale_gpu(const TimingConfig& config, uint64_t reference_rays);

/// The configuration of the modeled machine: `config` with compute_units and the DRAM
/// bandwidth of `gpu`, and gpu_scale 1 (what the simulator and the cache hierarchy read).
TimingConfig scaled_machine(const TimingConfig& config, const ScaledGpu& gpu);

/// One documented parameter: its JSON key (dotted path), unit, meaning and default value.
struct ParameterInfo {
    std::string key;
    std::string unit;
    std::string doc;
    std::string default_value;  // as JSON text
};

/// Every parameter, in the order to_json writes them (for --help-config and the README).
std::vector<ParameterInfo> timing_parameters();

}  // namespace bvhsim::timing
