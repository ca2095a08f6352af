// The sensitivity variants and their band (sensitivity.h; ranges and sources in ../README.md).
#include "bvhsim/timing/sensitivity.h"

#include <nlohmann/json.hpp>

namespace bvhsim::timing {
namespace {

using json = nlohmann::json;

void add_uint(std::vector<SensitivityVariant>& out, const TimingConfig& nominal,
              const char* parameter, uint64_t TimingConfig::*member, uint64_t low, uint64_t high) {
    for (const auto& [end, value] : {std::pair{"low", low}, std::pair{"high", high}}) {
        if (nominal.*member == value) continue;
        TimingConfig config = nominal;
        config.*member = value;
        out.push_back({parameter, end, json(value).dump(), config, std::nullopt});
    }
}

// A cache level's associativity at `low` and `high` ways, each end kept only where the level's
// sets stay a power of two (TimingConfig::validate).
void add_ways(std::vector<SensitivityVariant>& out, const TimingConfig& nominal,
              const char* parameter, CacheLevelConfig TimingConfig::*level, uint64_t low,
              uint64_t high) {
    for (const auto& [end, ways] : {std::pair{"low", low}, std::pair{"high", high}}) {
        if ((nominal.*level).ways == ways) continue;
        TimingConfig config = nominal;
        (config.*level).ways = ways;
        try {
            config.validate();
        } catch (const std::invalid_argument&) {
            continue;
        }
        out.push_back({parameter, end, json(ways).dump(), config, std::nullopt});
    }
}

void add_distributions(std::vector<SensitivityVariant>& out, const TimingConfig& nominal) {
    const std::pair<const char*, WaveDistribution> ends[] = {{"low", WaveDistribution::kRoundRobin},
                                                             {"high", WaveDistribution::kBlocked}};
    for (const auto& [end, distribution] : ends) {
        if (nominal.wave_distribution == distribution) continue;
        TimingConfig config = nominal;
        config.wave_distribution = distribution;
        out.push_back({"gpu.wave_distribution", end,
                       json(wave_distribution_name(distribution)).dump(), config, std::nullopt});
    }
}

}  // namespace

std::vector<SensitivityVariant> sensitivity_variants(const TimingConfig& nominal) {
    std::vector<SensitivityVariant> out;
    add_uint(out, nominal, "gpu.waves_per_cu", &TimingConfig::waves_per_cu, 8, 32);
    add_uint(out, nominal, "shader.alu_cycles_per_iteration",
             &TimingConfig::alu_cycles_per_iteration, 12, 48);
    add_uint(out, nominal, "ray_accelerator.box_latency", &TimingConfig::box_latency_cycles, 3, 16);
    add_uint(out, nominal, "ray_accelerator.triangle_latency",
             &TimingConfig::triangle_latency_cycles, 8, 44);
    add_uint(out, nominal, "memory.l0_lines_per_cycle", &TimingConfig::l0_lines_per_cycle, 1, 4);
    add_distributions(out, nominal);
    add_ways(out, nominal, "memory.l0.ways", &TimingConfig::l0, 2, 16);
    add_ways(out, nominal, "memory.l1.ways", &TimingConfig::l1, 4, 64);
    add_ways(out, nominal, "memory.l2.ways", &TimingConfig::l2, 4, 64);
    if (nominal.infinity_cache_enabled) {
        add_ways(out, nominal, "memory.infinity_cache.ways", &TimingConfig::infinity_cache, 4, 64);
        // Low end: Navi23's 32 MiB, or the share a real frame's other traffic (render targets,
        // textures) leaves the BVH; high end: the whole 128 MiB (the default).
        TimingConfig small = nominal;
        small.infinity_cache.size_bytes = 32ull * 1024 * 1024;
        if (small.infinity_cache.size_bytes < nominal.infinity_cache.size_bytes)
            out.push_back({"memory.infinity_cache.size_bytes", "low",
                           json(small.infinity_cache.size_bytes).dump(), small, std::nullopt});
    }
    add_uint(out, nominal, "memory.dram.latency", &TimingConfig::dram_latency_cycles, 509, 1120);
    if (nominal.warm_across_dispatches) {
        TimingConfig cold = nominal;
        cold.warm_across_dispatches = false;
        out.push_back({"memory.warm_across_dispatches", "low", "false", cold, std::nullopt});
    }
    return out;
}

void add_policy_cycle_variants(std::vector<SensitivityVariant>& out, const TimingConfig& nominal) {
    for (const auto& [end, cycles] :
         {std::pair{"low", kPolicyCyclesLow}, std::pair{"high", kPolicyCyclesHigh}})
        out.push_back({"lod_policy.extra_test_cycles", end, json(cycles).dump(), nominal, cycles});
}

uint64_t variant_policy_cycles(const SensitivityVariant& variant, uint64_t policy_cycles) {
    return policy_cycles > 0 && variant.policy_cycles ? *variant.policy_cycles : policy_cycles;
}

json sensitivity_json(uint64_t nominal_exact, uint64_t nominal_lod,
                      const std::vector<SensitivityResult>& results) {
    const auto relative = [](uint64_t exact, uint64_t lod) {
        return exact == 0 ? json(nullptr)
                          : json(static_cast<double>(lod) / static_cast<double>(exact));
    };
    const json nominal = relative(nominal_exact, nominal_lod);
    json band = {{"nominal", nominal},
                 {"min", nominal},
                 {"max", nominal},
                 {"min_parameter", "nominal"},
                 {"max_parameter", "nominal"}};
    json variants = json::array();
    for (const SensitivityResult& r : results) {
        const json value = relative(r.cycles_exact, r.cycles_lod);
        variants.push_back({{"parameter", r.parameter},
                            {"end", r.end},
                            {"value", json::parse(r.value)},
                            {"cycles_exact", r.cycles_exact},
                            {"cycles_lod", r.cycles_lod},
                            {"relative_cycles", value}});
        if (value.is_null() || nominal.is_null()) continue;
        const std::string name = r.parameter + "=" + r.value;
        if (value.get<double>() < band["min"].get<double>()) {
            band["min"] = value;
            band["min_parameter"] = name;
        }
        if (value.get<double>() > band["max"].get<double>()) {
            band["max"] = value;
            band["max_parameter"] = name;
        }
    }
    return {{"relative_cycles", band}, {"variants", variants}};
}

}  // namespace bvhsim::timing
