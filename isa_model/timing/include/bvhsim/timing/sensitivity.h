// Sensitivity of the modeled cycles to the parameters the sources leave open (those tagged [A]
// or [I] in isa_model/timing/README.md): each moved to the low and the high end of its
// plausible range (the README's "Sensitivity" table gives each range and its source), the same
// streams re-timed, and the spread of the LOD / exact cycle ratio reported.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "bvhsim/timing/timing_config.h"

namespace bvhsim::timing {

struct SensitivityVariant {
    std::string parameter;  ///< the configuration key moved ("gpu.waves_per_cu", ...)
    std::string end;        ///< "low" or "high"
    std::string value;      ///< the value it takes, as JSON text
    TimingConfig config;    ///< the nominal configuration with that one change
    /// The LOD acceptance policy's extra RA cycles per LOD box test in this variant, in place of
    /// the policy's own (AcceptPolicy::extra_test_cycles), for a policy that adds any; unset:
    /// the policy's own. Only the policy-cost variants set it (add_policy_cycle_variants).
    std::optional<uint64_t> policy_cycles;
};

/// The ends of the policy-cost assumption (docs/lod_policies.md §3 and §6, [A]): a policy
/// that adds work to the LOD test (dither, coverage: 1 cycle nominal) costs 0 cycles if it
/// overlaps the size test and 2 if it takes a pipeline stage of its own.
inline constexpr uint64_t kPolicyCyclesLow = 0, kPolicyCyclesHigh = 2;

/// Appends the policy-cost variants, "lod_policy.extra_test_cycles" low 0 / high 2 (the
/// nominal configuration, policy_cycles set): for runs whose policy adds LOD-test cycles.
void add_policy_cycle_variants(std::vector<SensitivityVariant>& out, const TimingConfig& nominal);

/// The policy cycles a variant times a run with: its override where the run's policy adds
/// cycles (`policy_cycles` > 0), else the run's (a policy without extra work, e.g. paper, has
/// no cost to vary: its variant is the nominal frame).
uint64_t variant_policy_cycles(const SensitivityVariant& variant, uint64_t policy_cycles);

/// The variants around `nominal`, in a fixed order: gpu.waves_per_cu 8 / 32,
/// shader.alu_cycles_per_iteration 12 / 48, ray_accelerator.box_latency 3 / 16,
/// ray_accelerator.triangle_latency 8 / 44, memory.l0_lines_per_cycle 4 (high; the default 1
/// is the low end), gpu.wave_distribution round_robin / blocked, the ways of L0 (2 / 16), GL1,
/// L2 and the Infinity Cache (4 / 64 each), the Infinity Cache's size 32 MiB (low; the
/// default 128 MiB is the high end), memory.dram.latency 509 / 1120,
/// memory.warm_across_dispatches false (cold caches: the low end of cache warmth). A variant
/// equal to the nominal value, or one whose cache sets would not be a power of two, is left
/// out.
std::vector<SensitivityVariant> sensitivity_variants(const TimingConfig& nominal);

/// One re-timing: the variant's exact and LOD cycles.
struct SensitivityResult {
    std::string parameter;
    std::string end;
    std::string value;
    uint64_t cycles_exact = 0;
    uint64_t cycles_lod = 0;
};

/// {"relative_cycles": {"nominal", "min", "max", "min_parameter", "max_parameter"},
///  "variants": [{"parameter", "end", "value", "cycles_exact", "cycles_lod",
///  "relative_cycles"}]}. min and max range over the nominal and every variant (a parameter
/// "nominal" when no variant goes below or above it); relative values are null where the
/// exact cycles are 0.
nlohmann::json sensitivity_json(uint64_t nominal_exact, uint64_t nominal_lod,
                                const std::vector<SensitivityResult>& results);

}  // namespace bvhsim::timing
