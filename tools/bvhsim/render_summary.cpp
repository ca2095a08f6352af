#include "render_summary.h"

#include <cstdarg>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>

#include "bvhsim/render/environment.h"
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

std::string number(std::optional<double> v) {
    return v ? std::to_string(*v) : std::string("n/a");
}

void append_costs(std::string& out, const render::RenderComparison& c) {
    auto count = [](const Json& v) { return v.get<unsigned long long>(); };
    const render::RenderResult &exact = *c.exact, &lod = *c.lod;
    append(out, "%s, %s, T = %s deg: %llu rays\n", c.scene.c_str(),
           render::mode_name(c.settings.mode), number(c.settings.policy.angle_degrees).c_str(),
           count(cost(lod, "rays")));
    append(out,
           "  reads     exact %llu  lod %llu (box %llu, tri %llu, range %llu)  relative %.4f\n",
           count(cost(exact, "node_reads")), count(cost(lod, "node_reads")),
           count(cost(lod, "box_instructions")), count(cost(lod, "tri_instructions")),
           count(cost(lod, "range_reads")), relative(c, "node_reads").get<double>());
    append(out, "  traversal exact %.3f s  lod %.3f s  relative %.4f\n",
           cost(exact, "traversal_seconds").get<double>(),
           cost(lod, "traversal_seconds").get<double>(),
           relative(c, "traversal_seconds").get<double>());
    if (!exact.timing) return;
    append(out, "  cycles    exact %llu  lod %llu  relative %.4f  (gpu scale %s)\n",
           count(cost(exact, "cycles")), count(cost(lod, "cycles")),
           relative(c, "cycles").get<double>(), number(exact.timing->gpu.scale).c_str());
    append(out, "  regime    exact %s\n            lod   %s\n",
           timing::regime_json(exact.timing->regime()).dump().c_str(),
           lod.timing ? timing::regime_json(lod.timing->regime()).dump().c_str() : "null");
}

void append_lighting(std::string& out, const render::RenderComparison& c) {
    const render::RenderSettings& s = c.settings;
    if (s.mode != render::RenderMode::kPt) return;
    append(out, "  lighting  %zu punctual lights, %zu emissive triangles, environment %s%s\n",
           c.punctual_lights, c.emissive_triangles,
           render::environment_kind_name(s.environment.kind),
           s.environment.default_sky ? " (the default sky)" : "");
}

void append_errors(std::string& out, const render::ComparisonErrors& errors) {
    const std::pair<const char*, const render::ImageError*> against_exact[] = {
        {"error", &errors.lod}, {"noise_floor", &errors.noise_floor}};
    for (const auto& [name, e] : against_exact)
        append(out, "  %-11s rmse %s  relmse %s (eps %s)  flip %s\n", name,
               number(e->metrics.rmse).c_str(), number(e->metrics.relmse).c_str(),
               number(e->metrics.relmse_eps).c_str(), number(e->flip_mean).c_str());
    if (!errors.reference) return;
    const render::ReferenceErrors& ref = *errors.reference;
    append(out, "  reference %d spp, seed %u, key %s (%s)\n", ref.info.spp, ref.info.seed,
           ref.info.key.c_str(), ref.info.reused ? "reused from the cache" : "rendered");
    auto line = [&](const char* name, double rmse, double relmse, std::optional<double> flip,
                    double bias) {
        append(out, "  %-11s rmse %s  relmse %s  flip %s  mean_bias %s\n", name,
               number(rmse).c_str(), number(relmse).c_str(), number(flip).c_str(),
               number(bias).c_str());
    };
    line("exact/ref", ref.exact.rmse, ref.exact.relmse, ref.exact.flip_mean, ref.exact.mean_bias);
    line("lod/ref", ref.lod.rmse, ref.lod.relmse, ref.lod.flip_mean, ref.lod.mean_bias);
    if (ref.bias)
        line("lod_bias", ref.bias->error.metrics.rmse, ref.bias->error.metrics.relmse,
             ref.bias->error.flip_mean, ref.bias->mean_bias);
}

}  // namespace

std::string render_summary(const render::RenderComparison& c,
                           const render::ComparisonErrors& errors) {
    std::string out;
    append_costs(out, c);
    append_lighting(out, c);
    if (auto band = render::sensitivity_json(c); !band.is_null())
        append(out, "  band      %s\n", band["relative_cycles"].dump().c_str());
    append_errors(out, errors);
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
