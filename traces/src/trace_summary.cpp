#include "bvhsim/traces/trace_summary.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "bvhsim/scene/fingerprint.h"
#include "bvhsim/traversal/traversal_backend.h"

namespace bvhsim::traces {

nlohmann::ordered_json trace_summary(TraceReader& reader) {
    TraceBlock block;
    nlohmann::ordered_json by_type = nlohmann::json::object();
    uint64_t stored = 0;
    while (reader.next(block)) {
        auto& entry = by_type[block.ray_type +
                              (block.bounce ? "/bounce " + std::to_string(block.bounce) : "")];
        if (entry.is_null())
            entry = {{"rays", 0},
                     {"instructions", 0},
                     {"box_fetches", 0},
                     {"tri_fetches", 0},
                     {"proxies", 0}};
        const traversal::CounterTotals sums = traversal::total(block.counters);
        entry["rays"] = entry["rays"].get<uint64_t>() + block.rays.size();
        entry["instructions"] =
            entry["instructions"].get<uint64_t>() + block.stream_pointers.size();
        entry["box_fetches"] = entry["box_fetches"].get<uint64_t>() + sums.box_fetches;
        entry["tri_fetches"] = entry["tri_fetches"].get<uint64_t>() + sums.tri_fetches;
        entry["proxies"] = entry["proxies"].get<uint64_t>() + sums.proxies;
        stored += block.stored_bytes;
    }
    const auto& h = reader.header();
    const auto& t = reader.totals();
    const double rays = static_cast<double>(std::max<uint64_t>(t.rays, 1));
    const double instructions = static_cast<double>(std::max<uint64_t>(t.instructions, 1));
    char tsharp[64];
    std::snprintf(tsharp, sizeof tsharp, "%08x %08x %08x %08x", h.tsharp[0], h.tsharp[1],
                  h.tsharp[2], h.tsharp[3]);
    return {{"version", std::to_string(h.version_major) + "." + std::to_string(h.version_minor)},
            {"fingerprint", scene::fingerprint_hex(h.fingerprint)},
            {"image_words", h.image_words},
            {"image_embedded", reader.image().has_value()},
            {"tsharp", tsharp},
            {"watertight", (h.model_options & BVH_OPTION_WATERTIGHT) != 0},
            {"stack_limit", h.stack_limit},
            {"blocks", t.blocks},
            {"rays", t.rays},
            {"instructions", t.instructions},
            {"file_bytes", reader.file_bytes()},
            {"bytes_per_ray", reader.file_bytes() / rays},
            {"bytes_per_instruction", stored / instructions},
            {"by_ray_type", by_type},
            {"settings", reader.settings()}};
}

}  // namespace bvhsim::traces
