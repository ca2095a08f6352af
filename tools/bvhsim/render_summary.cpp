#include "render_summary.h"

#include <cstdarg>
#include <cstdio>
#include <string>

#include "bvhsim/render/render_fields.h"

namespace bvhsim::cli {
namespace {

using Json = nlohmann::ordered_json;

// Appends printf-formatted text to `out`.
[[gnu::format(printf, 2, 3)]] void append(std::string& out, const char* format, ...) {
    va_list args, again;
    va_start(args, format);
    va_copy(again, args);
    const int size = std::vsnprintf(nullptr, 0, format, args);
    va_end(args);
    std::string text(static_cast<size_t>(size) + 1, '\0');
    std::vsnprintf(text.data(), text.size(), format, again);
    va_end(again);
    text.resize(static_cast<size_t>(size));
    out += text;
}

// One render's total cost `name`, as stats.json's exact and lod objects write it.
Json cost(const render::RenderResult& result, std::string_view name) {
    return render::cost_field(name).read(result.cost.total());
}

// The LOD / exact ratio `name`, as stats.json's relative object writes it.
Json relative(const render::RenderComparison& c, std::string_view name) {
    return render::relative_field(name).read({*c.exact, *c.lod});
}

}  // namespace

std::string render_summary(const render::RenderComparison& c, const nlohmann::ordered_json& stats) {
    std::string out;
    auto value = [](const Json& v) {
        return v.is_number() ? std::to_string(v.get<double>()) : std::string("n/a");
    };
    auto count = [](const Json& v) { return v.get<unsigned long long>(); };
    const render::RenderResult &exact = *c.exact, &lod = *c.lod;
    append(out, "%s, %s, T = %s deg: %llu rays\n", stats["scene"].get<std::string>().c_str(),
           stats["settings"]["mode"].get<std::string>().c_str(),
           value(stats["settings"]["angle_degrees"]).c_str(), count(cost(lod, "rays")));
    append(out,
           "  fetches   exact %llu  lod %llu (box %llu, tri %llu, range %llu)  relative %.4f\n",
           count(cost(exact, "node_reads")), count(cost(lod, "node_reads")),
           count(cost(lod, "box_instructions")), count(cost(lod, "tri_instructions")),
           count(cost(lod, "range_reads")), relative(c, "node_reads").get<double>());
    append(out, "  traversal exact %.3f s  lod %.3f s  relative %.4f\n",
           cost(exact, "traversal_seconds").get<double>(),
           cost(lod, "traversal_seconds").get<double>(),
           relative(c, "traversal_seconds").get<double>());
    if (cost(exact, "cycles").is_number()) {
        append(out, "  cycles    exact %llu  lod %llu  relative %.4f  (gpu scale %s)\n",
               count(cost(exact, "cycles")), count(cost(lod, "cycles")),
               relative(c, "cycles").get<double>(), value(stats["timing"]["gpu_scale"]).c_str());
        append(out, "  regime    exact %s\n            lod   %s\n",
               stats["exact"]["regime"].dump().c_str(), stats["lod"]["regime"].dump().c_str());
    }
    if (stats["settings"].contains("environment"))
        append(out, "  lighting  %s punctual lights, %s emissive triangles, environment %s%s\n",
               stats["lights"]["punctual"].dump().c_str(),
               stats["lights"]["emissive_triangles"].dump().c_str(),
               stats["settings"]["environment"].get<std::string>().c_str(),
               stats["settings"]["default_sky"].get<bool>() ? " (the default sky)" : "");
    if (stats.contains("sensitivity"))
        append(out, "  band      %s\n", stats["sensitivity"]["relative_cycles"].dump().c_str());
    for (const char* key : {"error", "noise_floor"}) {
        const auto& m = stats[key];
        append(out, "  %-11s rmse %s  relmse %s (eps %s)  flip %s\n", key, value(m["rmse"]).c_str(),
               value(m["relmse"]).c_str(), value(m["relmse_eps"]).c_str(),
               value(m["flip_mean"]).c_str());
    }
    if (stats.contains("vs_reference")) {
        const auto& ref = stats["reference"];
        append(out, "  reference %d spp, seed %u, key %s (%s)\n", ref["spp"].get<int>(),
               ref["seed"].get<unsigned>(), ref["key"].get<std::string>().c_str(),
               ref["reused"].get<bool>() ? "reused from the cache" : "rendered");
        auto line = [&](const char* name, const Json& m) {
            append(out, "  %-11s rmse %s  relmse %s  flip %s  mean_bias %s\n", name,
                   value(m["rmse"]).c_str(), value(m["relmse"]).c_str(),
                   value(m["flip_mean"]).c_str(), value(m["mean_bias"]).c_str());
        };
        line("exact/ref", stats["vs_reference"]["exact"]);
        line("lod/ref", stats["vs_reference"]["lod"]);
        if (stats.contains("lod_bias")) line("lod_bias", stats["lod_bias"]);
    }
    return out;
}

void print_render_warnings(const nlohmann::ordered_json& stats) {
    for (const auto& warning : stats["warnings"])
        std::fprintf(stderr, "warning: %s\n", warning.get<std::string>().c_str());
}

void print_render_result(const nlohmann::ordered_json& stats, const std::string& summary,
                         bool json) {
    if (json) {
        std::fputs((stats.dump(2) + "\n").c_str(), stdout);
        return;
    }
    std::fputs(summary.c_str(), stdout);
    print_render_warnings(stats);
}

}  // namespace bvhsim::cli
