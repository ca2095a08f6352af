#include "render_summary.h"

#include <cstdio>
#include <string>

namespace bvhsim::cli {

void print_render_summary(const nlohmann::ordered_json& stats) {
    auto value = [](const nlohmann::ordered_json& v) {
        return v.is_number() ? std::to_string(v.get<double>()) : std::string("n/a");
    };
    const auto& e = stats["exact"];
    const auto& l = stats["lod"];
    std::printf("%s, %s, T = %s deg: %llu rays\n", stats["scene"].get<std::string>().c_str(),
                stats["settings"]["mode"].get<std::string>().c_str(),
                value(stats["settings"]["angle_degrees"]).c_str(),
                l["rays"].get<unsigned long long>());
    std::printf(
        "  fetches   exact %llu  lod %llu (box %llu, tri %llu, range %llu)  relative %.4f\n",
        e["node_reads"].get<unsigned long long>(), l["node_reads"].get<unsigned long long>(),
        l["box_instructions"].get<unsigned long long>(),
        l["tri_instructions"].get<unsigned long long>(), l["range_reads"].get<unsigned long long>(),
        stats["relative"]["node_reads"].get<double>());
    std::printf("  traversal exact %.3f s  lod %.3f s  relative %.4f\n",
                e["traversal_seconds"].get<double>(), l["traversal_seconds"].get<double>(),
                stats["relative"]["traversal_seconds"].get<double>());
    if (e["cycles"].is_number()) {
        std::printf("  cycles    exact %llu  lod %llu  relative %.4f  (gpu scale %s)\n",
                    e["cycles"].get<unsigned long long>(), l["cycles"].get<unsigned long long>(),
                    stats["relative"]["cycles"].get<double>(),
                    value(stats["timing"]["gpu_scale"]).c_str());
        std::printf("  regime    exact %s\n            lod   %s\n", e["regime"].dump().c_str(),
                    l["regime"].dump().c_str());
    }
    if (stats["settings"].contains("environment"))
        std::printf("  lighting  %s punctual lights, %s emissive triangles, environment %s%s\n",
                    stats["lights"]["punctual"].dump().c_str(),
                    stats["lights"]["emissive_triangles"].dump().c_str(),
                    stats["settings"]["environment"].get<std::string>().c_str(),
                    stats["settings"]["default_sky"].get<bool>() ? " (the default sky)" : "");
    if (stats.contains("sensitivity"))
        std::printf("  band      %s\n", stats["sensitivity"]["relative_cycles"].dump().c_str());
    for (const char* key : {"error", "noise_floor"}) {
        const auto& m = stats[key];
        std::printf("  %-11s rmse %s  relmse %s (eps %s)  flip %s\n", key, value(m["rmse"]).c_str(),
                    value(m["relmse"]).c_str(), value(m["relmse_eps"]).c_str(),
                    value(m["flip_mean"]).c_str());
    }
    if (stats.contains("vs_reference")) {
        const auto& ref = stats["reference"];
        std::printf("  reference %d spp, seed %u, key %s (%s)\n", ref["spp"].get<int>(),
                    ref["seed"].get<unsigned>(), ref["key"].get<std::string>().c_str(),
                    ref["reused"].get<bool>() ? "reused from the cache" : "rendered");
        auto line = [&](const char* name, const nlohmann::ordered_json& m) {
            std::printf("  %-11s rmse %s  relmse %s  flip %s  mean_bias %s\n", name,
                        value(m["rmse"]).c_str(), value(m["relmse"]).c_str(),
                        value(m["flip_mean"]).c_str(), value(m["mean_bias"]).c_str());
        };
        line("exact/ref", stats["vs_reference"]["exact"]);
        line("lod/ref", stats["vs_reference"]["lod"]);
        if (stats.contains("lod_bias")) line("lod_bias", stats["lod_bias"]);
    }
    for (const auto& warning : stats["warnings"])
        std::fprintf(stderr, "warning: %s\n", warning.get<std::string>().c_str());
}

}  // namespace bvhsim::cli
