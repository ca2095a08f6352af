// bvhsim scenes [--json]: lists the built-in scenes with their triangle counts and named views
// (for --view; docs/cli.md). Each scene is generated to count it, so the listing also shows
// generation times.
#include <chrono>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "bvhsim/scene/builtin_scenes.h"
#include "cli_args.h"
#include "view_options.h"

namespace bvhsim::cli {

namespace {

struct SceneSummary {
    std::string name, description;
    std::size_t triangles = 0, vertices = 0, materials = 0, textures = 0, emissive = 0;
    double seconds = 0.0;
    std::vector<scene::View> views;
};

SceneSummary summarise(const scene::BuiltinScene& builtin) {
    const auto start = std::chrono::steady_clock::now();
    const scene::Scene generated = builtin.generate();
    SceneSummary summary;
    summary.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    summary.name = builtin.name;
    summary.description = builtin.description;
    summary.triangles = generated.triangle_count();
    summary.vertices = generated.positions.size();
    summary.materials = generated.materials.size();
    summary.textures = generated.textures.size();
    summary.views = generated.views;
    for (std::size_t t = 0; t < generated.triangle_count(); ++t)
        summary.emissive += generated.triangle_is_emissive(t) ? 1 : 0;
    return summary;
}

}  // namespace

int run_scenes(Args args) {
    OptionParser options("scenes", "[--json]");
    options.flag("json", "print one JSON object instead of a table");
    if (!options.parse(args)) return 0;

    std::vector<SceneSummary> summaries;
    for (const scene::BuiltinScene& builtin : scene::builtin_scenes())
        summaries.push_back(summarise(builtin));

    if (options.flag_set("json")) {
        nlohmann::ordered_json list = nlohmann::ordered_json::array();
        for (const SceneSummary& s : summaries) {
            nlohmann::ordered_json views = nlohmann::ordered_json::array();
            for (const scene::View& v : s.views) views.push_back(view_json(v));
            list.push_back({{"name", s.name},
                            {"description", s.description},
                            {"triangles", s.triangles},
                            {"vertices", s.vertices},
                            {"materials", s.materials},
                            {"textures", s.textures},
                            {"emissive_triangles", s.emissive},
                            {"generate_seconds", s.seconds},
                            {"default", s.name == scene::kDefaultSceneName},
                            {"views", views}});
        }
        std::cout << nlohmann::ordered_json{{"scenes", list}}.dump(2) << '\n';
        return 0;
    }
    std::printf("%-16s %12s %9s  %s\n", "scene", "triangles", "seconds", "description");
    for (const SceneSummary& s : summaries) {
        std::printf("%-16s %12zu %9.3f  %s%s\n", s.name.c_str(), s.triangles, s.seconds,
                    s.description.c_str(), s.name == scene::kDefaultSceneName ? " (default)" : "");
        std::string names;
        for (const scene::View& v : s.views) names += (names.empty() ? "" : ", ") + v.name;
        std::printf("%-16s %12s %9s  views (--view): %s\n", "", "", "", names.c_str());
    }
    return 0;
}

}  // namespace bvhsim::cli
