#include "bvhsim/visits/visit_report.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <utility>

#include "bvhsim/visits/distribution.h"

namespace bvhsim::visits {
namespace {

using Json = nlohmann::ordered_json;

enum Outcome { kHitBoth, kMissBoth, kMissToHit, kHitToMiss, kUnpaired, kOutcomes };
constexpr const char* kOutcomeNames[kOutcomes] = {"hit_both", "miss_both", "miss_to_hit",
                                                  "hit_to_miss", "unpaired"};

struct Sums {
    uint64_t rays = 0, box = 0, tri = 0, proxies = 0, misses = 0;
    void add(const RayRecord& r) {
        rays += 1;
        box += r.box_fetches;
        tri += r.tri_fetches;
        proxies += r.proxies;
        misses += r.hit ? 0 : 1;
    }
};

double share(double part, double whole) {
    return whole > 0.0 ? part / whole : 0.0;
}

std::string group_name(const BatchGroup& g) {
    return g.ray_type + "/" + std::to_string(g.bounce) + "/" + std::to_string(g.ordinal);
}

// Each run's outcome per ray. Rays pair by batch (type, bounce, ordinal) and index and must
// be the same query; with one run every ray is its own partner (nothing changes).
struct Pairing {
    std::vector<Outcome> exact, lod;
};

Pairing pair_rays(const RunVisits* exact, const RunVisits* lod) {
    Pairing out;
    if (!exact || !lod) {
        const RunVisits* run = exact ? exact : lod;
        std::vector<Outcome> own;
        for (const RayRecord& r : run->rays) own.push_back(r.hit ? kHitBoth : kMissBoth);
        (exact ? out.exact : out.lod) = own;
        return out;
    }
    std::map<std::string, uint32_t> exact_group;
    for (uint32_t g = 0; g < exact->groups.size(); ++g)
        exact_group[group_name(exact->groups[g])] = g;
    std::map<std::pair<uint32_t, uint32_t>, size_t> exact_ray;  // (group, index) -> ray
    for (size_t i = 0; i < exact->rays.size(); ++i)
        exact_ray[{exact->rays[i].group, exact->rays[i].index}] = i;
    out.exact.assign(exact->rays.size(), kUnpaired);
    out.lod.assign(lod->rays.size(), kUnpaired);
    for (size_t i = 0; i < lod->rays.size(); ++i) {
        const RayRecord& l = lod->rays[i];
        const auto g = exact_group.find(group_name(lod->groups[l.group]));
        if (g == exact_group.end()) continue;
        const auto e = exact_ray.find({g->second, l.index});
        if (e == exact_ray.end() || exact->rays[e->second].key != l.key) continue;
        const bool hit_exact = exact->rays[e->second].hit, hit_lod = l.hit;
        const Outcome o = hit_exact && hit_lod     ? kHitBoth
                          : !hit_exact && !hit_lod ? kMissBoth
                          : hit_lod                ? kMissToHit
                                                   : kHitToMiss;
        out.lod[i] = o;
        out.exact[e->second] = o;
    }
    return out;
}

Json fetches_per_ray(const RunVisits& run, const std::vector<size_t>& rays) {
    std::vector<double> values;
    values.reserve(rays.size());
    for (size_t i : rays) values.push_back(run.rays[i].box_fetches + run.rays[i].tri_fetches);
    Json d = distribution_json(values);
    d.erase("min");
    d.erase("p10");
    return d;
}

Json changed_json(const std::vector<Outcome>& outcomes, const std::vector<size_t>& rays,
                  bool compared) {
    if (!compared) return nullptr;
    uint64_t miss_to_hit = 0, hit_to_miss = 0, unpaired = 0;
    for (size_t i : rays) {
        miss_to_hit += outcomes[i] == kMissToHit;
        hit_to_miss += outcomes[i] == kHitToMiss;
        unpaired += outcomes[i] == kUnpaired;
    }
    return {{"count", miss_to_hit + hit_to_miss},
            {"miss_to_hit", miss_to_hit},
            {"hit_to_miss", hit_to_miss},
            {"fraction", share(miss_to_hit + hit_to_miss, rays.size())},
            {"unpaired", unpaired}};
}

Json rays_section(const RunVisits& run, const std::vector<Outcome>& outcomes, bool compared) {
    std::vector<size_t> all(run.rays.size());
    std::map<std::string, std::vector<size_t>> by_type;
    for (size_t i = 0; i < run.rays.size(); ++i) {
        all[i] = i;
        by_type[run.groups[run.rays[i].group].ray_type].push_back(i);
    }
    auto section = [&](const std::vector<size_t>& rays) {
        Sums sums, missed;
        for (size_t i : rays) {
            sums.add(run.rays[i]);
            if (!run.rays[i].hit) missed.add(run.rays[i]);
        }
        Json out;
        out["count"] = sums.rays;
        out["miss_fraction"] = share(sums.misses, sums.rays);
        out["miss_fetch_share"] = share(missed.box + missed.tri, sums.box + sums.tri);
        out["changed_outcome"] = changed_json(outcomes, rays, compared);
        out["fetches_per_ray"] = fetches_per_ray(run, rays);
        return out;
    };
    Json out = section(all);
    Json types = Json::object();
    for (const auto& [type, rays] : by_type) types[type] = section(rays);
    out["by_ray_type"] = std::move(types);
    return out;
}

const std::vector<DepthRow>& depth_rows(const RunVisits& run, const std::string& type) {
    static const std::vector<DepthRow> none;
    if (type.empty()) return run.by_depth;
    const auto found = run.by_type_depth.find(type);
    return found == run.by_type_depth.end() ? none : found->second;
}

// All rays' rows, or with `type` that ray type's.
Json by_depth_section(const RunVisits& run, const RunVisits* exact, const std::string& type = "") {
    const std::vector<DepthRow>& rows_of_run = depth_rows(run, type);
    const std::vector<DepthRow>* base_rows = exact ? &depth_rows(*exact, type) : nullptr;
    Json rows = Json::array();
    const size_t depths = std::max(rows_of_run.size(), base_rows ? base_rows->size() : 0);
    for (size_t d = 0; d < depths; ++d) {
        const DepthRow row = d < rows_of_run.size() ? rows_of_run[d] : DepthRow{};
        Json out = {{"depth", d},
                    {"box_fetches", row.box_fetches},
                    {"tri_fetches", row.tri_fetches},
                    {"origin_inside_fetches", row.origin_inside_fetches},
                    {"proxies", row.proxies},
                    {"lod_tests", row.lod_tests},
                    {"proxy_passes", row.proxy_passes},
                    {"coverage_reads", row.coverage_reads}};
        if (exact) {
            const DepthRow base = d < base_rows->size() ? (*base_rows)[d] : DepthRow{};
            out["box_fetches_saved"] = static_cast<int64_t>(base.box_fetches - row.box_fetches);
            out["tri_fetches_saved"] = static_cast<int64_t>(base.tri_fetches - row.tri_fetches);
        }
        rows.push_back(std::move(out));
    }
    return rows;
}

// The fetch-per-ray histogram as [fetches, rays] pairs (exact values, sparse).
Json histogram_pairs(const std::map<uint32_t, uint64_t>& counts) {
    Json out = Json::array();
    for (const auto& [fetches, rays] : counts) out.push_back({fetches, rays});
    return out;
}

bool of_type(const RunVisits& run, const RayRecord& ray, const std::string& type) {
    return type.empty() || run.groups[ray.group].ray_type == type;
}

// All rays' outcomes (with fetch histograms), or with `type` that ray type's.
Json by_outcome_section(const RunVisits& run, const std::vector<Outcome>& outcomes,
                        const RunVisits* exact, const std::vector<Outcome>* exact_outcomes,
                        const std::string& type = "") {
    Sums sums[kOutcomes], base[kOutcomes], all, all_base;
    std::map<uint32_t, uint64_t> histogram[kOutcomes];
    for (size_t i = 0; i < run.rays.size(); ++i) {
        if (!of_type(run, run.rays[i], type)) continue;
        sums[outcomes[i]].add(run.rays[i]);
        all.add(run.rays[i]);
        histogram[outcomes[i]][run.rays[i].box_fetches + run.rays[i].tri_fetches] += 1;
    }
    if (exact)
        for (size_t i = 0; i < exact->rays.size(); ++i)
            if (of_type(*exact, exact->rays[i], type)) {
                base[(*exact_outcomes)[i]].add(exact->rays[i]);
                all_base.add(exact->rays[i]);
            }
    const double total = static_cast<double>(all.box + all.tri);
    const double saved_total = static_cast<double>(all_base.box + all_base.tri) - total;
    Json out;
    for (int o = 0; o < kOutcomes; ++o) {
        Json entry = {
            {"rays", sums[o].rays},       {"ray_fraction", share(sums[o].rays, all.rays)},
            {"box_fetches", sums[o].box}, {"tri_fetches", sums[o].tri},
            {"proxies", sums[o].proxies}, {"fetch_share", share(sums[o].box + sums[o].tri, total)}};
        if (exact) {
            const int64_t box_saved = static_cast<int64_t>(base[o].box - sums[o].box);
            const int64_t tri_saved = static_cast<int64_t>(base[o].tri - sums[o].tri);
            entry["box_fetches_saved"] = box_saved;
            entry["tri_fetches_saved"] = tri_saved;
            entry["saving_share"] = share(static_cast<double>(box_saved + tri_saved), saved_total);
        }
        if (type.empty()) entry["fetch_histogram"] = histogram_pairs(histogram[o]);
        out[kOutcomeNames[o]] = std::move(entry);
    }
    return out;
}

Json accepted_section(const RunVisits& run, const BvhNodeMemory& memory) {
    std::vector<double> depth, diagonal, distance, ratio, parent_ratio, triangles;
    for (const ProxyEvent& p : run.accepted) {
        depth.push_back(p.depth);
        diagonal.push_back(p.diagonal);
        distance.push_back(p.distance);
        ratio.push_back(p.ratio);
        parent_ratio.push_back(p.parent_ratio);
        triangles.push_back(static_cast<double>(triangles_under(memory, p.node)));
    }
    Json out;
    out["count"] = run.accepted.size();
    out["depth"] = distribution_json(depth);
    out["diagonal"] = distribution_json(diagonal);
    out["distance"] = distribution_json(distance);
    out["ratio"] = distribution_json(ratio);
    out["parent_ratio"] = distribution_json(parent_ratio);
    out["triangles"] = distribution_json(triangles);
    Json edges = Json::array(), counts = Json::array();
    for (int i = 0; i <= RatioHistogram::kBins; ++i) edges.push_back(RatioHistogram::edge(i));
    for (uint64_t c : run.candidate_ratios.counts) counts.push_back(c);
    out["candidate_ratio_histogram"] = {{"edges", edges}, {"counts", counts}};
    return out;
}

std::string pointer_hex(uint32_t pointer) {
    char text[11];
    std::snprintf(text, sizeof text, "0x%08x", pointer);
    return text;
}

Json hot_nodes_section(const RunVisits& run, const BvhNodeMemory& memory, size_t n) {
    std::vector<std::pair<uint32_t, const NodeFetches*>> nodes;
    nodes.reserve(run.nodes.size());
    for (const auto& [pointer, stats] : run.nodes) nodes.emplace_back(pointer, &stats);
    const size_t keep = std::min(n, nodes.size());
    std::partial_sort(nodes.begin(), nodes.begin() + static_cast<std::ptrdiff_t>(keep), nodes.end(),
                      [](const auto& a, const auto& b) {
                          return a.second->fetches != b.second->fetches
                                     ? a.second->fetches > b.second->fetches
                                     : a.first < b.first;
                      });
    const double total = static_cast<double>(run.box_fetches + run.tri_fetches);
    Json out = Json::array();
    for (size_t i = 0; i < keep; ++i) {
        const auto& [pointer, stats] = nodes[i];
        out.push_back({{"node", pointer_hex(pointer)},
                       {"kind", stats->box ? "box" : "triangle"},
                       {"depth", stats->depth},
                       {"box_diagonal", stats->diagonal},
                       {"triangles", triangles_under(memory, pointer)},
                       {"fetches", stats->fetches},
                       {"fetch_share", share(stats->fetches, total)}});
    }
    return out;
}

// Fetch totals grouped by `key` (ray type or bounce), with savings against `exact`.
template <typename Key>
Json grouped_totals(const RunVisits& run, const RunVisits* exact, const Key& key) {
    std::map<std::string, Sums> sums, base;
    for (const RayRecord& r : run.rays) sums[key(run.groups[r.group])].add(r);
    if (exact)
        for (const RayRecord& r : exact->rays) base[key(exact->groups[r.group])].add(r);
    for (const auto& [name, s] : base) sums.try_emplace(name);
    Json out = Json::object();
    for (const auto& [name, s] : sums) {
        Json entry = {{"rays", s.rays},
                      {"box_fetches", s.box},
                      {"tri_fetches", s.tri},
                      {"proxies", s.proxies},
                      {"miss_fraction", share(s.misses, s.rays)}};
        if (exact) {
            const Sums& b = base[name];
            entry["box_fetches_saved"] = static_cast<int64_t>(b.box - s.box);
            entry["tri_fetches_saved"] = static_cast<int64_t>(b.tri - s.tri);
        }
        out[name] = std::move(entry);
    }
    return out;
}

Json run_section(const RunVisits& run, const std::vector<Outcome>& outcomes, const RunVisits* exact,
                 const std::vector<Outcome>* exact_outcomes, bool compared,
                 const BvhNodeMemory& memory, const ReportOptions& options) {
    Json out;
    Json totals = {{"box_fetches", run.box_fetches},
                   {"tri_fetches", run.tri_fetches},
                   {"proxies", run.proxies},
                   {"rays", run.rays.size()},
                   {"lod_tests", run.lod_tests},
                   {"proxy_passes", run.proxy_passes},
                   {"coverage_reads", run.coverage_reads}};
    if (exact) {
        totals["box_fetches_saved"] = static_cast<int64_t>(exact->box_fetches - run.box_fetches);
        totals["tri_fetches_saved"] = static_cast<int64_t>(exact->tri_fetches - run.tri_fetches);
    }
    out["totals"] = std::move(totals);
    out["rays"] = rays_section(run, outcomes, compared);
    out["by_depth"] = by_depth_section(run, exact);
    out["by_outcome"] = by_outcome_section(run, outcomes, exact, exact_outcomes);
    out["accepted"] = accepted_section(run, memory);
    out["hot_nodes"] = hot_nodes_section(run, memory, options.hot_nodes);
    Json by_type = grouped_totals(run, exact, [](const BatchGroup& g) { return g.ray_type; });
    for (auto& [type, entry] : by_type.items()) {  // each ray type's depth and outcome profile
        uint64_t inside = 0;
        for (const DepthRow& row : depth_rows(run, type)) inside += row.origin_inside_fetches;
        entry["origin_inside_fetches"] = inside;
        entry["by_depth"] = by_depth_section(run, exact, type);
        entry["by_outcome"] = by_outcome_section(run, outcomes, exact, exact_outcomes, type);
    }
    out["by_ray_type"] = std::move(by_type);
    out["by_bounce"] =
        grouped_totals(run, exact, [](const BatchGroup& g) { return std::to_string(g.bounce); });
    return out;
}

// The report's older keys call counts of instructions "fetches" (each instruction fetches one
// node); every object carrying one also carries its correctly named key, appended with the
// same value (keys are extended, never renamed: docs/conventions.md §4; docs/visits.md §Keys).
constexpr std::pair<const char*, const char*> kInstructionNames[] = {
    {"box_fetches", "box_instructions"},
    {"tri_fetches", "tri_instructions"},
    {"origin_inside_fetches", "origin_inside_instructions"},
    {"box_fetches_saved", "box_instructions_saved"},
    {"tri_fetches_saved", "tri_instructions_saved"},
    {"fetch_share", "instruction_share"},
    {"miss_fetch_share", "miss_instruction_share"},
    {"fetches_per_ray", "instructions_per_ray"},
    {"fetch_histogram", "instruction_histogram"},
    {"fetches", "instructions"}};

void add_instruction_names(Json& node) {
    if (node.is_array())
        for (Json& item : node) add_instruction_names(item);
    if (!node.is_object()) return;
    for (auto& item : node.items()) add_instruction_names(item.value());
    for (const auto& [old_name, new_name] : kInstructionNames)
        if (node.contains(old_name) && !node.contains(new_name)) node[new_name] = node[old_name];
}

}  // namespace

const std::vector<std::pair<std::string, std::string>>& visits_renamed_keys() {
    static const std::vector<std::pair<std::string, std::string>> names(
        std::begin(kInstructionNames), std::end(kInstructionNames));
    return names;
}

uint64_t triangles_under(const BvhNodeMemory& memory, uint32_t node) {
    const uint32_t type = bvh_node_type(node);
    if (bvh_is_triangle_type(type)) return 1;
    const uint64_t word = bvh_node_byte_offset(node) / 4u;
    if (!bvh_is_box_type(type) || word + BVH_BOX32_WORDS > memory.word_count) return 0;
    if (type == BVH_NODE_BOX32)
        return bvh_load_u32(memory.words, word + BVH_BOX32_TRIANGLE_COUNT_WORD);
    uint64_t sum = 0;  // box16 nodes carry no count
    for (uint32_t i = 0; i < 4; ++i) {
        const uint32_t child = bvh_load_u32(memory.words, word + BVH_BOX32_CHILD_WORD + i);
        if (child != BVH_INVALID_NODE) sum += triangles_under(memory, child);
    }
    return sum;
}

nlohmann::ordered_json visits_report(const RunVisits* exact, const RunVisits* lod,
                                     const BvhNodeMemory& memory, const ReportOptions& options) {
    const Pairing pairing = pair_rays(exact, lod);
    const bool compared = exact && lod;
    Json out;
    out["compared"] = compared;
    if (exact)
        out["exact"] =
            run_section(*exact, pairing.exact, nullptr, nullptr, compared, memory, options);
    if (lod)
        out["lod"] = run_section(*lod, pairing.lod, exact, compared ? &pairing.exact : nullptr,
                                 compared, memory, options);
    add_instruction_names(out);
    return out;
}

}  // namespace bvhsim::visits
