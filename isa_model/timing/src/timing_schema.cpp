#include "bvhsim/timing/timing_schema.h"

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bvhsim/timing/timing_config.h"

namespace bvhsim::timing {
namespace {

using stats::Field;
using stats::integer;
using stats::number;
using stats::shape;
using stats::Shape;
using stats::text;

// The type of a parameter from its default value's JSON form.
stats::FieldType parameter_type(const std::string& default_json) {
    const auto value = nlohmann::json::parse(default_json);
    if (value.is_boolean()) return stats::boolean();
    if (value.is_number_integer()) return integer();
    if (value.is_number()) return number();
    // gpu.scale: "auto" in a configuration file, the resolved number in a report's echo.
    if (value == "auto") return stats::scalar();
    return text();
}

// TimingConfig's nested objects, from the one table of parameters (timing_config.cpp): a
// shape per dotted prefix ("TimingConfig.memory.l0"), a field per last key part.
void add_config_shapes(stats::Registry& registry) {
    std::map<std::string, Shape> shapes;  // by name; children are fields of their parents
    std::vector<std::string> order;
    auto shape_of = [&](const std::string& name) -> Shape& {
        if (!shapes.count(name)) {
            shapes[name] = {name, "timing model parameters under this key (README)", {}};
            order.push_back(name);
        }
        return shapes[name];
    };
    shape_of("TimingConfig").doc = "the resolved timing model configuration, every key";
    for (const ParameterInfo& parameter : timing_parameters()) {
        std::string parent = "TimingConfig", rest = parameter.key;
        for (size_t dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
            const std::string part = rest.substr(0, dot), child = parent + "." + part;
            Shape& parent_shape = shape_of(parent);
            bool known = false;
            for (const Field& f : parent_shape.fields) known = known || f.name == part;
            if (!known)
                parent_shape.fields.push_back({part, shape(child), "", "the " + part + " keys"});
            shape_of(child);
            parent = child;
            rest = rest.substr(dot + 1);
        }
        shape_of(parent).fields.push_back(
            {rest, parameter_type(parameter.default_value), parameter.unit, parameter.doc});
    }
    for (const std::string& name : order) registry.add(shapes[name]);
}

void add_cache_shapes(stats::Registry& registry) {
    const std::vector<Field> level = {
        {"hits", integer(), "lines", "line lookups that hit"},
        {"merged", integer(), "lines", "misses merged into a miss already in flight"},
        {"misses", integer(), "lines", "line lookups sent to the next level"},
        {"accesses", integer(), "lines", "hits + merged + misses"},
        {"hit_rate", number(), "fraction", "hits / accesses (0 without accesses)"}};
    registry.add({"CacheLevel", "one cache level's line lookups", level});
    std::vector<Field> infinity = level;
    infinity.push_back(
        {"enabled", stats::boolean(), "", "the configuration has an Infinity Cache"});
    registry.add({"InfinityCacheLevel", "the Infinity Cache's line lookups", infinity});
    registry.add({"DramTraffic",
                  "lines read from DRAM",
                  {{"accesses", integer(), "lines", "128-byte lines read"},
                   {"bytes", integer(), "bytes", "accesses x memory.line_bytes"}}});
    registry.add({"CacheStats",
                  "the cache hierarchy of the run",
                  {{"l0", shape("CacheLevel"), "", "per-CU vector L0"},
                   {"l1", shape("CacheLevel"), "", "GL1 per shader array"},
                   {"l2", shape("CacheLevel"), "", "L2"},
                   {"infinity_cache", shape("InfinityCacheLevel"), "", "Infinity Cache"},
                   {"unique_lines", integer(), "lines", "distinct lines touched"},
                   {"dram", shape("DramTraffic"), "", "DRAM reads"}}});
}

void add_report_parts(stats::Registry& registry) {
    registry.add({"TimingCycles",
                  "modeled cycles",
                  {{"total", integer(), "cycles", "cycle the last wave finished"},
                   {"per_ray", number(), "cycles/ray", "total / rays"},
                   {"mean_wave", number(), "cycles", "mean wave lifetime (finish - start)"}}});
    registry.add({"RayAccelerator",
                  "the ray accelerators' busy time, summed over CUs",
                  {{"busy_cycles", integer(), "cycles", "cycles an accelerator worked"},
                   {"idle_cycles", integer(), "cycles", "CUs x total - busy"},
                   {"utilisation", number(), "fraction", "busy / (CUs x total)"}}});
    registry.add({"TimingFetches",
                  "memory traffic of the instructions",
                  {{"nodes", integer(), "nodes", "distinct nodes per wave instruction, summed"},
                   {"node_bytes", integer(), "bytes",
                    "those nodes' bytes (box32 128, box16, triangle and range 64)"},
                   {"lines", integer(), "lines", "L0 line lookups"},
                   {"ranges", integer(), "reads", "proxy triangle-range reads (stream type 7)"}}});
    registry.add({"TimingInstructions",
                  "instructions issued",
                  {{"lane", integer(), "instructions", "one per active lane per wave instruction"},
                   {"wave", integer(), "instructions", "one per wave iteration"},
                   {"box", integer(), "instructions", "lane instructions on box nodes"},
                   {"triangle", integer(), "instructions", "lane instructions on triangle nodes"},
                   {"user", integer(), "instructions", "lane instructions on user nodes"}}});
    registry.add({"MemoryLatency",
                  "cycles per wave instruction booked to each level",
                  {{"dram", number(), "cycles", ""},
                   {"infinity_cache", number(), "cycles", ""},
                   {"l0", number(), "cycles", ""},
                   {"l1", number(), "cycles", ""},
                   {"l2", number(), "cycles", ""}}});
    registry.add({"LatencyBreakdown",
                  "where a wave instruction's time went (README: latency)",
                  {{"unit", text(), "", "\"cycles per wave instruction\""},
                   {"definition", text(), "", "how the phases are cut"},
                   {"alu_wait", number(), "cycles", "ready for ALU work, waiting for its SIMD"},
                   {"alu", number(), "cycles", "the loop body's ALU work"},
                   {"l0_wait", number(), "cycles", "waiting for L0 tag lookups"},
                   {"memory", shape("MemoryLatency"), "", "waiting for node data, by level"},
                   {"ra_wait", number(), "cycles", "data present, waiting for the ray accelerator"},
                   {"ra", number(), "cycles", "the box or triangle test pipeline"},
                   {"total", number(), "cycles", "the mean iteration time"}}});
    registry.add({"TimingRegime",
                  "what bounds the run (README: regimes)",
                  {{"waves_per_slot", number(), "waves/slot", "waves / resident wave slots"},
                   {"total_over_balanced", number(), "ratio",
                    "total cycles / (summed wave lifetimes / slots); above 1.25: tail-dominated"},
                   {"ra_utilisation", number(), "fraction", "ray accelerator busy fraction"},
                   {"dram_bytes_per_cycle", number(), "bytes/cycle", "DRAM reads per cycle"},
                   {"infinity_cache_hit_rate", number(), "fraction", "Infinity Cache hit rate"},
                   {"bound", text(), "", "\"memory\", \"ray accelerator\" or \"latency\""}}});
    registry.add({"ModeledGpu",
                  "the machine after gpu.scale",
                  {{"scale", number(), "fraction", "the modeled fraction of the full GPU"},
                   {"compute_units", integer(), "CUs", "max(1, round(72 x scale))"},
                   {"shader_arrays", integer(), "arrays", "CUs / gpu.cus_per_shader_array"},
                   {"wave_slots", integer(), "waves", "CUs x gpu.waves_per_cu"},
                   {"dram_bandwidth_gb_per_s", number(), "GB/s", "scaled with the CUs"}}});
}

void add_report(stats::Registry& registry) {
    registry.add(
        {"TimingReport",
         "one frame (or dispatch) timed by the model",
         {{"lod", stats::boolean(), "", "the streams used the extended instruction"},
          {"rays", integer(), "rays", "rays timed"},
          {"waves", integer(), "waves", "wave32 waves"},
          {"cycles", shape("TimingCycles"), "", "modeled cycles"},
          {"time_seconds", number(), "s", "total cycles / gpu.clock_ghz"},
          {"ra", shape("RayAccelerator"), "", "ray accelerator use"},
          {"cache", shape("CacheStats"), "", "the cache hierarchy"},
          {"fetches", shape("TimingFetches"), "", "memory traffic"},
          {"simt_efficiency", number(), "fraction", "lane / (wave x 32) instructions"},
          {"instructions", shape("TimingInstructions"), "", "instructions"},
          {"latency", shape("LatencyBreakdown"), "", "latency breakdown"},
          {"regime", shape("TimingRegime"), "", "what bounds the run"},
          {"dispatches", integer(), "dispatches", "dispatches in the frame"},
          {"gpu", shape("ModeledGpu"), "", "the modeled machine"},
          {"config", shape("TimingConfig"), "", "the configuration (the full GPU's values)"}}});
    registry.add({"TimingRelative",
                  "LOD / exact; null when the exact frame's is 0",
                  {{"cycles", number(true), "ratio", "total cycles"},
                   {"time_seconds", number(true), "ratio", "modeled time"},
                   {"lane_instructions", number(true), "ratio", "lane instructions"},
                   {"node_fetches", number(true), "ratio", "node fetches"},
                   {"node_bytes", number(true), "ratio", "bytes of the nodes fetched"},
                   {"line_fetches", number(true), "ratio", "L0 line lookups"},
                   {"dram_accesses", number(true), "ratio", "DRAM lines"}}});
    std::vector<Field> comparison = {
        {"baseline", shape("TimingReport"), "", "the exact instruction's frame"},
        {"exact", shape("TimingReport"), "", "the exact instruction's frame", false},
        {"lod", shape("TimingReport"), "", "the extended instruction's frame"},
        {"relative", shape("TimingRelative"), "", "LOD / exact"}};
    stats::deprecate(comparison, "baseline", "exact");
    registry.add({"TimingComparison", "an exact and an LOD frame, timed alike", comparison});
}

void add_sensitivity(stats::Registry& registry) {
    registry.add({"SensitivityVariant",
                  "one assumed parameter at one end of its range",
                  {{"parameter", text(), "", "the parameter's key"},
                   {"end", text(), "", "\"low\" or \"high\""},
                   {"value", stats::scalar(), "", "the parameter's value at that end (its unit)"},
                   {"cycles_exact", integer(), "cycles", "exact frame"},
                   {"cycles_lod", integer(), "cycles", "LOD frame"},
                   {"relative_cycles", number(true), "ratio", "cycles_lod / cycles_exact"}}});
    registry.add({"RelativeCyclesBand",
                  "the band of relative cycles over the variants",
                  {{"min", number(true), "ratio", "lowest relative cycles"},
                   {"max", number(true), "ratio", "highest relative cycles"},
                   {"min_parameter", text(true), "", "the variant giving min"},
                   {"max_parameter", text(true), "", "the variant giving max"},
                   {"nominal", number(true), "ratio", "with the defaults"}}});
    registry.add({"SensitivityBand",
                  "relative cycles with each assumed parameter at its ends",
                  {{"relative_cycles", shape("RelativeCyclesBand"), "", "the band"},
                   {"variants", stats::array_of("SensitivityVariant"), "", "every variant"}}});
}

}  // namespace

void add_timing_shapes(stats::Registry& registry) {
    add_config_shapes(registry);
    add_cache_shapes(registry);
    add_report_parts(registry);
    add_report(registry);
    add_sensitivity(registry);
}

}  // namespace bvhsim::timing
