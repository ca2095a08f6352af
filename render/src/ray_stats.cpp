#include "bvhsim/render/ray_stats.h"

#include "bvhsim/render/render_fields.h"

namespace bvhsim::render {

const char* ray_type_name(RayType type) {
    switch (type) {
        case RayType::kCamera:
            return "camera";
        case RayType::kAo:
            return "ao";
        case RayType::kBounce:
            return "bounce";
        case RayType::kShadow:
            return "shadow";
    }
    return "unknown";
}

void RayCost::add(const RayCost& other) {
    rays += other.rays;
    box_fetches += other.box_fetches;
    tri_fetches += other.tri_fetches;
    range_fetches += other.range_fetches;
    proxies += other.proxies;
    proxy_passes += other.proxy_passes;
    coverage_reads += other.coverage_reads;
    stack_overflows += other.stack_overflows;
    misses += other.misses;
    traversal_seconds += other.traversal_seconds;
    cycles += other.cycles;
    wave_cycles += other.wave_cycles;
    lane_instructions += other.lane_instructions;
    timed = timed || other.timed;
}

nlohmann::ordered_json RayCost::to_json() const {
    return fields_json(cost_fields(), *this);
}

RayCost RenderCost::total() const {
    RayCost sum;
    for (const auto& [key, cost] : m_costs) sum.add(cost);
    return sum;
}

std::map<int, RayCost> RenderCost::by_bounce() const {
    std::map<int, RayCost> out;
    for (const auto& [key, cost] : m_costs) out[key.second].add(cost);
    return out;
}

nlohmann::ordered_json RenderCost::to_json() const {
    nlohmann::ordered_json out = total().to_json();
    nlohmann::ordered_json by_type = nlohmann::ordered_json::object();
    std::map<RayType, RayCost> per_type;
    for (const auto& [key, cost] : m_costs) per_type[key.first].add(cost);
    for (const auto& [type, cost] : per_type) {
        nlohmann::ordered_json entry = cost.to_json();
        entry["by_bounce"] = nlohmann::ordered_json::object();
        for (const auto& [key, bounce_cost] : m_costs)
            if (key.first == type)
                entry["by_bounce"][std::to_string(key.second)] = bounce_cost.to_json();
        by_type[ray_type_name(type)] = entry;
    }
    out["by_ray_type"] = by_type;
    return out;
}

}  // namespace bvhsim::render
