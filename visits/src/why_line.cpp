#include "bvhsim/visits/why_line.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace bvhsim::visits {
namespace {

using Json = nlohmann::ordered_json;

// `object[key]`, or null when the key is missing (a const json must not index a missing key).
const Json& member(const Json& object, const char* key) {
    static const Json null_value;
    if (!object.is_object()) return null_value;
    const auto it = object.find(key);
    return it == object.end() ? null_value : *it;
}

double number(const Json& j, const char* key) {
    return j.contains(key) && j[key].is_number() ? j[key].get<double>() : 0.0;
}

std::string percent(double fraction) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f %%", 100.0 * fraction);
    return text;
}

std::string fixed(double value, int digits) {
    char text[32];
    std::snprintf(text, sizeof text, "%.*f", digits, value);
    return text;
}

// The ray type the extension acts on most (most accepted proxies), else the one carrying the
// most fetches.
std::string main_ray_type(const Json& run) {
    std::string best;
    double most_proxies = -1.0, most_fetches = -1.0;
    for (const auto& [type, entry] : member(run, "by_ray_type").items()) {
        const double proxies = number(entry, "proxies");
        const double fetches =
            number(entry, "box_instructions") + number(entry, "tri_instructions");
        if (proxies > most_proxies || (proxies == most_proxies && fetches > most_fetches)) {
            most_proxies = proxies;
            most_fetches = fetches;
            best = type;
        }
    }
    return best;
}

// "depth 0 carries" or "depths 0-k carry": the depths above the accepted proxies.
std::string depth_range(int count) {
    return count == 1 ? "depth 0 carries" : "depths 0-" + std::to_string(count - 1) + " carry";
}

struct Facts {
    std::string ray_type;
    double saving = 0, type_saving = 0, type_miss = 0, type_miss_fetch_share = 0,
           miss_both_share = 0;
    double origin_inside = 0, shallow_share = 0, error_saving = 0, error_rays = 0;
    double hit_saving = 0, unpaired_saving = 0, unpaired_rays = 0;
    std::string top_bounce;  ///< the bounce that saves the most fetches (renders with bounces)
    double top_bounce_saving = 0;
    double proxy_depth = 0, proxy_diagonal = 0, proxy_distance = 0;
    int shallow_depths = 0;  ///< depths 0 .. shallow_depths - 1: above the accepted proxies
    bool has_lod = false, compared = false, has_proxies = false;
};

Facts gather(const Json& report) {
    Facts f;
    f.has_lod = report.contains("lod");
    f.compared = report.value("compared", false);
    const Json& run = f.has_lod ? member(report, "lod") : member(report, "exact");
    const Json& totals = member(run, "totals");
    const double exact_fetches =
        number(totals, "box_instructions") + number(totals, "tri_instructions") +
        number(totals, "box_instructions_saved") + number(totals, "tri_instructions_saved");
    f.saving = exact_fetches > 0 ? (number(totals, "box_instructions_saved") +
                                    number(totals, "tri_instructions_saved")) /
                                       exact_fetches
                                 : 0.0;
    f.ray_type = main_ray_type(run);
    if (f.ray_type.empty()) return f;  // no rays
    // The facts of the ray type the extension acts on (AO rays in an AO workload): the
    // camera rays beside them are exact in both runs.
    const Json& type = member(member(run, "by_ray_type"), f.ray_type.c_str());
    const Json& type_rays = member(member(member(run, "rays"), "by_ray_type"), f.ray_type.c_str());
    const double type_saved =
        number(type, "box_instructions_saved") + number(type, "tri_instructions_saved");
    const double type_exact =
        number(type, "box_instructions") + number(type, "tri_instructions") + type_saved;
    f.type_saving = type_exact > 0 ? type_saved / type_exact : 0.0;
    f.type_miss = number(type_rays, "miss_fraction");
    f.type_miss_fetch_share = number(type_rays, "miss_instruction_share");
    f.miss_both_share =
        number(member(member(type, "by_outcome"), "miss_both"), "instruction_share");
    const Json& to_hit = member(member(type, "by_outcome"), "miss_to_hit");
    f.error_saving = number(to_hit, "saving_share");
    f.error_rays = number(to_hit, "ray_fraction");
    f.hit_saving = number(member(member(type, "by_outcome"), "hit_both"), "saving_share");
    f.unpaired_saving = number(member(member(type, "by_outcome"), "unpaired"), "saving_share");
    f.unpaired_rays = number(member(member(type, "by_outcome"), "unpaired"), "ray_fraction");
    double box = 0, inside = 0;
    for (const Json& row : member(type, "by_depth")) {
        box += number(row, "box_instructions");
        inside += number(row, "origin_inside_instructions");
    }
    f.origin_inside = box > 0 ? inside / box : 0.0;
    if (f.compared && member(run, "by_bounce").size() > 1) {
        double best = 0, all = 0;
        for (const auto& [bounce, entry] : member(run, "by_bounce").items()) {
            const double saved =
                number(entry, "box_instructions_saved") + number(entry, "tri_instructions_saved");
            all += saved;
            if (saved > best) {
                best = saved;
                f.top_bounce = bounce;
            }
        }
        f.top_bounce_saving = all > 0 ? best / all : 0.0;
    }
    const Json& accepted = member(run, "accepted");
    f.has_proxies = number(accepted, "count") > 0;
    if (f.has_proxies) {
        f.proxy_depth = number(member(accepted, "depth"), "p50");
        f.proxy_diagonal = number(member(accepted, "diagonal"), "p50");
        f.proxy_distance = number(member(accepted, "distance"), "p50");
        f.shallow_depths = static_cast<int>(number(member(accepted, "depth"), "p10"));
        double shallow = 0;
        for (const Json& row : member(type, "by_depth"))
            if (number(row, "depth") < f.shallow_depths) shallow += number(row, "box_instructions");
        f.shallow_share = box > 0 ? shallow / box : 0.0;
    }
    return f;
}

std::string sentence(const Facts& f, const std::string& label) {
    std::string s = label + ": ";
    if (!f.has_lod) return s + "an exact run only; no saving to explain";
    if (f.ray_type.empty()) return s + "no rays";
    const std::string rays = f.ray_type + " rays";
    if (f.compared)
        s += "the extension saves " + percent(f.saving) + " of node fetches (" +
             percent(f.type_saving) + " of " + f.ray_type + " fetches); ";
    else
        s += "LOD run without an exact baseline (no saving measured); ";
    if (f.type_miss > 0.0)
        s += percent(f.type_miss) + " of " + rays + " end on nothing and carry " +
             percent(f.type_miss_fetch_share) +
             " of their fetches (a miss gains nothing from a "
             "proxy); ";
    s += percent(f.origin_inside) + " of " + f.ray_type +
         " box fetches are boxes holding the ray origin "
         "(never accepted)";
    if (!f.has_proxies) return s + "; no proxy was accepted";
    if (f.shallow_depths > 0)
        s += "; " + depth_range(f.shallow_depths) + " " + percent(f.shallow_share) + " of " +
             f.ray_type + " box fetches";
    s += "; accepted proxies sit at median depth " + fixed(f.proxy_depth, 0) + ", diagonal " +
         fixed(f.proxy_diagonal, 3) + " at distance " + fixed(f.proxy_distance, 3);
    if (f.compared && f.error_rays > 0.0)
        s += "; " + percent(f.error_saving) + " of the " + f.ray_type + " saving comes from the " +
             percent(f.error_rays) + " of " + rays + " turned from a miss into a hit (error)";
    if (f.compared && f.unpaired_rays > 0)
        s += "; " + percent(f.unpaired_saving) + " of the " + f.ray_type + " saving is on the " +
             percent(f.unpaired_rays) + " of " + rays +
             " whose path the extension had already changed";
    if (!f.top_bounce.empty())
        s += "; bounce " + f.top_bounce + " saves the most (" + percent(f.top_bounce_saving) +
             " of all saved fetches)";
    return s;
}

Json reasons(const Facts& f) {
    struct Reason {
        const char* name;
        double size;
        std::string text;
    };
    std::vector<Reason> all = {{"misses", f.miss_both_share,
                                percent(f.miss_both_share) + " of " + f.ray_type +
                                    " fetches are on rays that miss in both runs: nothing "
                                    "to save"},
                               {"origin_inside", f.origin_inside,
                                percent(f.origin_inside) + " of " + f.ray_type +
                                    " box fetches hold the ray origin: never accepted"},
                               {"shallow", f.shallow_share,
                                percent(f.shallow_share) + " of " + f.ray_type +
                                    " box fetches lie above the depths where proxies are "
                                    "accepted"},
                               {"miss_to_hit", f.error_saving,
                                percent(f.error_saving) + " of the " + f.ray_type +
                                    " saving comes from rays turned from a miss into a hit"},
                               {"hit_saving", f.hit_saving,
                                percent(f.hit_saving) + " of the " + f.ray_type +
                                    " saving comes from rays that hit in both runs (work "
                                    "saved, the hit moved to a proxy)"},
                               {"diverged_saving", f.unpaired_saving,
                                percent(f.unpaired_saving) + " of the " + f.ray_type +
                                    " saving is on rays the LOD run traced differently "
                                    "(a path changed at an earlier bounce)"}};
    if (!f.compared || f.saving == 0.0) all.resize(3);
    std::stable_sort(all.begin(), all.end(),
                     [](const Reason& a, const Reason& b) { return a.size > b.size; });
    Json out = Json::array();
    for (size_t i = 0; i < std::min<size_t>(3, all.size()); ++i)
        out.push_back({{"reason", all[i].name}, {"share", all[i].size}, {"text", all[i].text}});
    return out;
}

}  // namespace

nlohmann::ordered_json why_json(const nlohmann::ordered_json& report, const std::string& label) {
    const Facts f = gather(report);
    Json facts = {{"saving_fraction", f.saving},
                  {"main_ray_type", f.ray_type},
                  {"main_ray_type_saving_fraction", f.type_saving},
                  {"main_ray_type_miss_fraction", f.type_miss},
                  {"main_ray_type_miss_fetch_share", f.type_miss_fetch_share},
                  {"miss_both_fetch_share", f.miss_both_share},
                  {"origin_inside_box_share", f.origin_inside},
                  {"shallow_depths", f.shallow_depths},
                  {"shallow_box_share", f.shallow_share},
                  {"miss_to_hit_saving_share", f.error_saving},
                  {"miss_to_hit_ray_fraction", f.error_rays},
                  {"hit_both_saving_share", f.hit_saving},
                  {"unpaired_saving_share", f.unpaired_saving},
                  {"unpaired_ray_fraction", f.unpaired_rays},
                  {"top_bounce", f.top_bounce.empty() ? Json(nullptr) : Json(f.top_bounce)},
                  {"top_bounce_saving_share", f.top_bounce_saving},
                  // the two *_fetch_share keys above count instructions: their correct names
                  {"main_ray_type_miss_instruction_share", f.type_miss_fetch_share},
                  {"miss_both_instruction_share", f.miss_both_share}};
    return {
        {"label", label}, {"why", sentence(f, label)}, {"facts", facts}, {"reasons", reasons(f)}};
}

}  // namespace bvhsim::visits
