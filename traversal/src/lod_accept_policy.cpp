#include "bvhsim/traversal/lod_accept_policy.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace bvhsim::traversal {
namespace {

std::string format_number(float value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", static_cast<double>(value));
    return text;
}

float parse_number(std::string_view text, std::string_view what) {
    const std::string copy(text);
    char* end = nullptr;
    const double value = std::strtod(copy.c_str(), &end);
    if (copy.empty() || end != copy.c_str() + copy.size() || !std::isfinite(value))
        throw std::invalid_argument(std::string(what) + " must be a number, got '" + copy + "'");
    return static_cast<float>(value);
}

// One `KEY=V` of a policy's parameter list.
void set_parameter(AcceptPolicy& policy, std::string_view key, std::string_view value) {
    if (policy.kind == AcceptKind::kDither && key == "spread") {
        policy.spread = parse_number(value, "dither's spread");
        if (!(policy.spread >= 0.0f && policy.spread <= 1.0f))
            throw std::invalid_argument("dither's spread must lie in [0, 1]");
    } else if (policy.kind == AcceptKind::kDistance && key == "at") {
        if (value != "entry" && value != "exit")
            throw std::invalid_argument("distance's at must be entry or exit");
        policy.at_exit = value == "exit";
    } else if (policy.kind == AcceptKind::kCoverage && key == "miss") {
        if (value != "pass" && value != "descend")
            throw std::invalid_argument("coverage's miss must be pass or descend");
        policy.descend = value == "descend";
    } else {
        throw std::invalid_argument("LOD policy has no parameter '" + std::string(key) + "'");
    }
}

AcceptKind parse_kind(std::string_view name) {
    if (name == "paper") return AcceptKind::kPaper;
    if (name == "dither") return AcceptKind::kDither;
    if (name == "distance") return AcceptKind::kDistance;
    if (name == "coverage") return AcceptKind::kCoverage;
    throw std::invalid_argument("unknown LOD policy '" + std::string(name) +
                                "' (paper, dither, distance, coverage)");
}

uint32_t mix(uint32_t h, uint32_t v) {
    h ^= v * 0xcc9e2d51u;
    h = (h << 13) | (h >> 19);
    return h * 5u + 0xe6546b64u;
}

uint32_t finalize(uint32_t h) {
    h ^= h >> 16;
    h *= 0x85ebca6bu;
    h ^= h >> 13;
    h *= 0xc2b2ae35u;
    return h ^ (h >> 16);
}

}  // namespace

std::string AcceptPolicy::name() const {
    switch (kind) {
        case AcceptKind::kDither:
            return "dither:spread=" + format_number(spread);
        case AcceptKind::kDistance:
            return at_exit ? "distance:at=exit" : "distance:at=entry";
        case AcceptKind::kCoverage:
            return descend ? "coverage:miss=descend" : "coverage:miss=pass";
        default:
            return "paper";
    }
}

uint32_t AcceptPolicy::word() const {
    switch (kind) {
        case AcceptKind::kDither:
            return BVH_LOD_POLICY_DITHER;
        case AcceptKind::kDistance:
            return BVH_LOD_POLICY_DISTANCE | (at_exit ? BVH_LOD_POLICY_OPTION : 0u);
        case AcceptKind::kCoverage:
            return BVH_LOD_POLICY_COVERAGE | (descend ? BVH_LOD_POLICY_OPTION : 0u);
        default:
            return BVH_LOD_POLICY_PAPER;
    }
}

float AcceptPolicy::param() const {
    return kind == AcceptKind::kDither ? spread : 0.0f;
}

uint64_t AcceptPolicy::extra_test_cycles() const {
    return kind == AcceptKind::kDither || kind == AcceptKind::kCoverage ? 1u : 0u;
}

AcceptPolicy parse_accept_policy(std::string_view text) {
    const size_t colon = text.find(':');
    AcceptPolicy policy;
    policy.kind = parse_kind(text.substr(0, colon));
    if (colon == std::string_view::npos) return policy;
    std::string_view rest = text.substr(colon + 1);
    while (true) {
        const size_t comma = rest.find(',');
        const std::string_view item = rest.substr(0, comma);
        const size_t equals = item.find('=');
        if (equals == std::string_view::npos)
            throw std::invalid_argument("LOD policy parameter '" + std::string(item) +
                                        "' is not KEY=V");
        set_parameter(policy, item.substr(0, equals), item.substr(equals + 1));
        if (comma == std::string_view::npos) break;
        rest = rest.substr(comma + 1);
    }
    return policy;
}

std::vector<AcceptPolicy> parse_accept_policies(std::string_view text) {
    // Split at commas; an item with '=' but no ':' continues the policy before it.
    std::vector<std::string> items;
    while (true) {
        const size_t comma = text.find(',');
        const std::string_view item = text.substr(0, comma);
        const bool continues = item.find('=') != std::string_view::npos &&
                               item.find(':') == std::string_view::npos && !items.empty();
        if (continues)
            items.back() += "," + std::string(item);
        else
            items.emplace_back(item);
        if (comma == std::string_view::npos) break;
        text = text.substr(comma + 1);
    }
    std::vector<AcceptPolicy> policies;
    for (const auto& item : items) {
        const AcceptPolicy policy = parse_accept_policy(item);
        for (const auto& known : policies)
            if (known == policy)
                throw std::invalid_argument("LOD policy '" + policy.name() + "' given twice");
        policies.push_back(policy);
    }
    return policies;
}

bool any_reads_coverage(const std::vector<AcceptPolicy>& policies) {
    return std::any_of(policies.begin(), policies.end(),
                       [](const AcceptPolicy& policy) { return policy.reads_coverage(); });
}

uint32_t ray_random(const BvhTraversalRay& ray) {
    uint32_t h = 0x9e3779b9u;
    for (int a = 0; a < 3; ++a) h = mix(h, std::bit_cast<uint32_t>(ray.origin[a]));
    for (int a = 0; a < 3; ++a) h = mix(h, std::bit_cast<uint32_t>(ray.dir[a]));
    return finalize(h);
}

void apply_accept_policy(BvhTraversalRay& ray, const AcceptPolicy& policy) {
    const uint32_t mask = BVH_LOD_POLICY_WORD_MASK << BVH_RAY_POLICY_SHIFT;
    ray.flags = (ray.flags & ~mask) | (policy.word() << BVH_RAY_POLICY_SHIFT);
    ray.lod_param = policy.param();
    ray.lod_random = policy.kind == AcceptKind::kPaper ? 0u : ray_random(ray);
}

}  // namespace bvhsim::traversal
