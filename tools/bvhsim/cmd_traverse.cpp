// bvhsim traverse: drives the traversal with camera or AO rays on a scene and reports node
// fetches per ray and traversal speed per backend, beside Embree (a node-visit report).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "backends/traversal_backend.h"
#include "bvhsim/cli_args.h"
#include "bvhsim/scene_setup.h"
#include "lod/ray_cone.h"
#include "rays/ray_batches.h"
#include "reference/embree_tracer.h"

namespace bvhsim::cli {
namespace {

struct Batch {
    std::vector<BvhTraversalRay> rays;
    traversal::TraversalResult result;
    double seconds = 0.0;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Traces twice and keeps the faster time (the first run also uploads the scene).
void timed_trace(traversal::TraversalBackend& backend, const bvh::BvhImage& image, Batch& batch) {
    const traversal::NodeImageView view{image.words, image.root_pointer()};
    batch.seconds = INFINITY;
    for (int run = 0; run < 2; ++run) {
        const auto start = std::chrono::steady_clock::now();
        backend.trace(view, batch.rays, {}, batch.result);
        batch.seconds = std::min(batch.seconds, seconds_since(start));
    }
}

nlohmann::ordered_json report(const Batch& batch, const std::string& backend) {
    const traversal::CounterTotals t = traversal::total(batch.result.counters);
    const double rays = static_cast<double>(std::max<uint64_t>(t.rays, 1));
    return {{"backend", backend},
            {"rays", t.rays},
            {"box_fetches_per_ray", t.box_fetches / rays},
            {"tri_fetches_per_ray", t.tri_fetches / rays},
            {"proxies_per_ray", t.proxies / rays},
            {"box_fetches", t.box_fetches},
            {"tri_fetches", t.tri_fetches},
            {"stack_overflows", t.stack_overflows},
            {"traversal_seconds", batch.seconds},
            {"rays_per_second", t.rays / batch.seconds}};
}

}  // namespace

int run_traverse(Args args) {
    OptionParser options("traverse", "--scene S [--rays ao|camera] [--angle T[,T...]] [options]");
    options.value("scene", "S", "built-in scene name or .gltf/.glb path", "loft")
        .value("rays", "KIND", "ao (any-hit, from the camera rays' hits) or camera", "ao")
        .value("size", "WxH", "camera rays", "320x180")
        .value("angle", "T[,T...]", "LOD cone half-angles in degrees (0 = exact)", "0,5,10,20,30,45")
        .value("ao-length", "L", "AO ray length in scene units (default: 0.1 x scene diagonal)")
        .value("ao-rays", "N", "AO rays per camera hit", "1")
        .value("backend", "B[,B...]", "cpu, opencl", "cpu")
        .value("threads", "N", "cpu threads (0 = all cores)", "0")
        .flag("embree", "also time Embree 3 (rtcIntersect1 / rtcOccluded1) on the same rays")
        .flag("json", "print JSON instead of a table");
    if (!options.parse(args)) return 0;
    const std::string kind = options.get("rays");
    if (kind != "ao" && kind != "camera") throw UsageError("--rays must be ao or camera");
    int width = 0, height = 0;
    if (std::sscanf(options.get("size").c_str(), "%dx%d", &width, &height) != 2 || width <= 0 || height <= 0 ||
        width > 16384 || height > 16384)
        throw UsageError("--size expects WxH with positive sizes, got '" + options.get("size") + "'");
    const auto angles = parse_number_list(options.get("angle"), "angle");
    for (float angle : angles) lod::check_policy({angle, 0.0f});
    const long long ao_per_hit = options.get_int("ao-rays");
    if (ao_per_hit < 1 || ao_per_hit > 1024) throw UsageError("--ao-rays must be in 1..1024");
    const long long threads = options.get_int("threads");
    if (threads < 0 || threads > 1024) throw UsageError("--threads must be in 0..1024");

    std::vector<std::unique_ptr<traversal::TraversalBackend>> backends;
    {
        std::stringstream names(options.get("backend"));
        for (std::string name; std::getline(names, name, ',');)
            backends.push_back(traversal::make_backend(name, static_cast<unsigned>(threads)));
    }

    const PreparedScene prepared = prepare_scene(options.get("scene"));
    const bvh::BvhImage& image = prepared.build.image;
    const float ao_length = options.has("ao-length") ? static_cast<float>(options.get_double("ao-length")) : 0.1f * prepared.size;
    if (!(ao_length > 0.0f) || !std::isfinite(ao_length)) throw UsageError("--ao-length must be positive");

    // Camera rays and their exact hits: the AO origins.
    Batch camera;
    camera.rays = rays::camera_rays(prepared.scene.camera, width, height, {1, 0, 0, 0});
    timed_trace(*backends.front(), image, camera);
    std::vector<rays::SurfacePoint> points;
    for (size_t i = 0; i < camera.rays.size(); ++i)
        points.push_back(rays::surface_point(prepared.scene, image, camera.rays[i], camera.result.hits[i]));

    std::unique_ptr<reference::EmbreeTracer> embree;
    if (options.flag_set("embree")) embree = std::make_unique<reference::EmbreeTracer>(prepared.scene);

    nlohmann::ordered_json out = {{"scene", options.get("scene")}, {"triangles", prepared.scene.triangle_count()},
                                  {"rays_kind", kind}, {"ao_length", ao_length}, {"results", nlohmann::json::array()}};
    for (float angle : angles) {
        Batch batch;
        if (kind == "camera") {
            batch.rays = camera.rays;
            const lod::RayCone cone = lod::ao_cone(angle);
            for (auto& ray : batch.rays) {
                ray.lod_tan = cone.tan_theta;
                ray.flags |= cone.lod_enabled() ? BVH_RAY_LOD : 0u;
            }
        } else {
            rays::AoSettings settings;
            settings.rays_per_hit = static_cast<int>(ao_per_hit);
            settings.length = ao_length;
            settings.angle_degrees = angle;
            batch.rays = rays::ao_rays(points, settings, prepared.size, {2, 0, 0, 1});
        }
        for (auto& backend : backends) {
            timed_trace(*backend, image, batch);
            nlohmann::ordered_json row = {{"angle", angle}};
            row.update(report(batch, backend->name()));
            out["results"].push_back(row);
        }
        if (embree) {
            std::vector<reference::EmbreeHit> hits(batch.rays.size());
            double best = INFINITY;
            for (int run = 0; run < 2; ++run) {
                const auto start = std::chrono::steady_clock::now();
                embree->trace(batch.rays, hits, static_cast<unsigned>(threads));
                best = std::min(best, seconds_since(start));
            }
            out["results"].push_back({{"angle", angle}, {"backend", "embree"}, {"rays", batch.rays.size()},
                                      {"traversal_seconds", best}, {"rays_per_second", batch.rays.size() / best}});
        }
    }
    if (options.flag_set("json")) {
        std::cout << out.dump(2) << '\n';
        return 0;
    }
    std::printf("%s: %zu triangles, %s rays%s\n", options.get("scene").c_str(), prepared.scene.triangle_count(), kind.c_str(),
                kind == "ao" ? (", length " + std::to_string(ao_length)).c_str() : "");
    std::printf("%7s  %-8s %9s %10s %10s %9s %12s\n", "angle", "backend", "rays", "box/ray", "tri/ray", "proxy/ray", "rays/s");
    for (const auto& row : out["results"]) {
        const bool ours = row.contains("box_fetches_per_ray");
        std::printf("%7.1f  %-8s %9llu %10s %10s %9s %12.0f\n", row["angle"].get<double>(),
                    row["backend"].get<std::string>().c_str(), row["rays"].get<unsigned long long>(),
                    ours ? std::to_string(row["box_fetches_per_ray"].get<double>()).substr(0, 7).c_str() : "-",
                    ours ? std::to_string(row["tri_fetches_per_ray"].get<double>()).substr(0, 7).c_str() : "-",
                    ours ? std::to_string(row["proxies_per_ray"].get<double>()).substr(0, 6).c_str() : "-",
                    row["rays_per_second"].get<double>());
    }
    return 0;
}

}  // namespace bvhsim::cli
