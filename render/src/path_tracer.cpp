// The path tracer (docs/traversal.md §2-3): a unidirectional path tracer with next-event
// estimation, as a wavefront loop over bounces. Per sample pass and bounce b:
//   1. trace the live paths' rays (camera rays exact; continuation rays with their cone),
//   2. shade each hit: emission (MIS-weighted against light sampling), one light sample on the
//      emissive triangles (area-sampled) with an exact any-hit shadow ray, one punctual light
//      drawn uniformly (punctual_lights.h) with its own shadow ray, one BSDF sample, Russian
//      roulette from rr_start_bounce on, the cone update (traversal::propagate,
//      traversal::scatter); a miss gathers the environment (environment.h),
//   3. trace the shadow rays (both kinds in one pass) and add the unoccluded light samples,
//   4. continue with the surviving paths.
// MIS: the power heuristic (Veach 1997, §9.2) between the BSDF density and the light density
// pdf_area * dist^2 / |cos_light|. At the last vertex (b = max_bounces) no BSDF ray follows, so
// the light sample takes full weight. Punctual lights are delta lights: next-event estimation
// only, no MIS. The environment is reached by BSDF sampling only (no next-event estimation to
// it, hence no MIS either), so every estimator stays unbiased. Proxy hits (LOD) shade
// with a stochastically picked triangle's material (shading_point.h); they never emit
// because the emissive mask keeps emitters exact.
#include <algorithm>
#include <cmath>
#include <utility>

#include "area_lights.h"
#include "bvhsim/render/environment.h"
#include "bvhsim/render/ray_tracer.h"
#include "bvhsim/render/renderers.h"
#include "bvhsim/traversal/parallel_for.h"
#include "bvhsim/traversal/ray_batches.h"
#include "bvhsim/traversal/ray_cone.h"
#include "frame_render.h"
#include "punctual_lights.h"
#include "shading_point.h"
#include "tile_timing.h"

namespace bvhsim::render {
namespace {

// Random dimensions per path vertex (key bounce = b); 0 and 1 are the camera jitter at b = 0.
enum Dimension : uint32_t {
    kProxyPick = 2,
    kProxyBaryU,
    kProxyBaryV,
    kLightPick,
    kLightU,
    kLightV,
    kLobe,
    kDirU,
    kDirV,
    kRoulette,
    kPunctualPick,  // after the others, so scenes without punctual lights draw as before
};

constexpr float kShadowShorten = 1.0f - 1e-4f;  // stop short of the light point's triangle

struct PathState {
    glm::vec3 throughput{1.0f};
    glm::vec3 radiance{0.0f};
    traversal::RayCone cone;  // the cone of the ray being traced
    float bsdf_pdf = 0.0f;    // density of the ray being traced (MIS at an emitter hit)
};

// What shading one hit produces: up to two shadow rays (the area light's, then the punctual
// light's), each with the light it adds when unoccluded.
struct VertexOutput {
    bool next = false, range_fetch = false;
    int shadows = 0;
    BvhTraversalRay shadow_rays[2]{}, next_ray{};
    glm::vec3 light_contributions[2]{};

    void add_shadow(const BvhTraversalRay& ray, glm::vec3 contribution) {
        shadow_rays[shadows] = ray;
        light_contributions[shadows] = contribution;
        ++shadows;
    }
};

float power_heuristic(float a, float b) {
    const float a2 = a * a, b2 = b * b;
    return a2 + b2 > 0.0f && std::isfinite(a2 + b2) ? a2 / (a2 + b2) : (a > b ? 1.0f : 0.0f);
}

float max_component(glm::vec3 v) {
    return std::max(v.x, std::max(v.y, v.z));
}

class PathTracer {
  public:
    PathTracer(const RenderContext& context, const RenderSettings& settings)
        : m_context(context),
          m_settings(settings),
          m_lights(*context.scene, *context.image),
          m_punctual(*context.scene),
          m_environment(
              resolve_environment(settings.environment, scene::has_light(*context.scene))),
          m_offset(settings.origin_offset * context.scene_size) {}

    // Shades the hit of path `path` at vertex `bounce`, for sample pass `sample`.
    VertexOutput shade(PathState& path, uint32_t pixel, int sample, int bounce,
                       const BvhTraversalRay& ray, const BvhTraversalHit& hit) const {
        VertexOutput out;
        if (hit.kind == BVH_HIT_NONE) {
            gather_environment(path, ray);
            return out;
        }
        const traversal::RandomKey key{m_settings.seed, pixel, static_cast<uint32_t>(sample),
                                       static_cast<uint32_t>(bounce)};
        auto rnd = [&](uint32_t d) { return traversal::random_float(key, d); };
        const ShadingPoint p = shade_hit(m_context, m_settings, ray, hit,
                                         {rnd(kProxyPick), rnd(kProxyBaryU), rnd(kProxyBaryV)});
        out.range_fetch = p.proxy;
        if (!p.valid) return out;
        const glm::vec3 dir(ray.dir[0], ray.dir[1], ray.dir[2]);
        const glm::vec3 wo = -dir;
        add_emission(path, p, bounce, hit.t, wo);
        const bool last = bounce >= m_settings.max_bounces;
        const traversal::RayCone cone = shadow_cone(path, bounce, hit.t);
        sample_light(path, p, wo, last, cone, {rnd(kLightPick), rnd(kLightU), rnd(kLightV)}, out);
        sample_punctual(path, p, wo, cone, rnd(kPunctualPick), out);
        if (last) return out;
        const BsdfSample s =
            bsdf_sample(p.material, p.shading_normal, wo, rnd(kLobe), rnd(kDirU), rnd(kDirV));
        if (!s.valid || !(glm::dot(s.wi, p.geometric_normal) > 0.0f)) return out;
        path.throughput *= s.weight;
        path.bsdf_pdf = s.pdf;
        if (bounce + 1 >= m_settings.rr_start_bounce) {
            const float survive = std::min(0.95f, max_component(path.throughput));
            if (!(rnd(kRoulette) < survive)) return out;
            path.throughput /= survive;
        }
        // docs/traversal.md §2-3: the cone grows along the segment, then the vertex sets its angle.
        const bool specular =
            s.specular_lobe && p.material.roughness < m_settings.specular_roughness;
        path.cone = traversal::scatter(traversal::propagate(path.cone, hit.t), !specular,
                                       m_settings.policy);
        out.next = true;
        out.next_ray = traversal::make_ray(p.position + p.geometric_normal * m_offset, s.wi,
                                           INFINITY, path.cone, 0u);
        return out;
    }

  private:
    // docs/traversal.md §2-3 keeps direct-light shadow rays exact; with ShadowCone::kDeeper, those
    // leaving the second vertex on carry the arriving segment's cone (its angle, grown to the
    // vertex).
    traversal::RayCone shadow_cone(const PathState& path, int bounce, float distance) const {
        if (m_settings.shadow_cone == ShadowCone::kExact || bounce < 1)
            return traversal::camera_cone();
        return traversal::propagate(path.cone, distance);
    }

    void add_emission(PathState& path, const ShadingPoint& p, int bounce, float distance,
                      glm::vec3 wo) const {
        if (p.emission == glm::vec3(0.0f)) return;
        float weight = 1.0f;
        if (bounce > 0 && !m_lights.empty()) {
            const float cos_light = std::fabs(glm::dot(p.geometric_normal, wo));
            const float light_pdf = m_lights.pdf_area() * distance * distance / cos_light;
            weight = power_heuristic(path.bsdf_pdf, light_pdf);
        }
        path.radiance += path.throughput * p.emission * weight;
    }

    void sample_light(const PathState& path, const ShadingPoint& p, glm::vec3 wo, bool last,
                      const traversal::RayCone& cone, glm::vec3 u, VertexOutput& out) const {
        if (m_lights.empty()) return;
        const LightSample light = m_lights.sample(u.x, u.y, u.z);
        const glm::vec3 origin = p.position + p.geometric_normal * m_offset;
        const glm::vec3 to_light = light.position - origin;
        const float distance = glm::length(to_light);
        if (!(distance > 0.0f)) return;
        const glm::vec3 wl = to_light / distance;
        const float cos_surface = glm::dot(p.shading_normal, wl);
        const float cos_light = std::fabs(glm::dot(light.normal, wl));
        if (!(cos_surface > 0.0f) || !(glm::dot(p.geometric_normal, wl) > 0.0f) ||
            !(cos_light > 0.0f))
            return;
        const glm::vec3 f = bsdf_eval(p.material, p.shading_normal, wo, wl);
        if (f == glm::vec3(0.0f) || light.radiance == glm::vec3(0.0f)) return;
        const float light_pdf = light.pdf_area * distance * distance / cos_light;
        const float weight =
            last ? 1.0f
                 : power_heuristic(light_pdf, bsdf_pdf(p.material, p.shading_normal, wo, wl));
        const glm::vec3 contribution =
            path.throughput * f * light.radiance * (cos_surface * weight / light_pdf);
        if (!std::isfinite(max_component(contribution))) return;
        // Any-hit; exact unless shadow_cone() gave the path's cone. A proxy occludes.
        out.add_shadow(
            traversal::make_ray(origin, wl, distance * kShadowShorten, cone, BVH_RAY_ANY_HIT),
            contribution);
    }

    // One punctual light, drawn uniformly: f x E x cos, E its irradiance (punctual_lights.h).
    // Its shadow ray has the same cone as the area light's (shadow_cone()): exact, or with
    // --shadow-cone deeper from the second vertex on a LOD ray, whose proxies occlude.
    void sample_punctual(const PathState& path, const ShadingPoint& p, glm::vec3 wo,
                         const traversal::RayCone& cone, float u_pick, VertexOutput& out) const {
        if (m_punctual.empty()) return;
        // Evaluated at the surface point itself (the offset would bias the 1 / d^2 of a near
        // light); the shadow ray leaves the offset origin.
        const glm::vec3 origin = p.position + p.geometric_normal * m_offset;
        const PunctualSample light = m_punctual.sample(p.position, u_pick);
        if (!light.valid) return;
        const glm::vec3 wl = light.direction;
        const float cos_surface = glm::dot(p.shading_normal, wl);
        if (!(cos_surface > 0.0f) || !(glm::dot(p.geometric_normal, wl) > 0.0f)) return;
        const glm::vec3 f = bsdf_eval(p.material, p.shading_normal, wo, wl);
        if (f == glm::vec3(0.0f)) return;
        const glm::vec3 contribution = path.throughput * f * light.irradiance * cos_surface;
        if (!std::isfinite(max_component(contribution))) return;
        out.add_shadow(traversal::make_ray(origin, wl, light.distance, cone, BVH_RAY_ANY_HIT),
                       contribution);
    }

    // An escaped ray gathers the environment (BSDF sampling only, so no MIS weight).
    void gather_environment(PathState& path, const BvhTraversalRay& ray) const {
        if (m_environment.kind == EnvironmentKind::kNone) return;
        const glm::vec3 dir(ray.dir[0], ray.dir[1], ray.dir[2]);
        path.radiance += path.throughput * environment_radiance(m_environment, dir);
    }

    const RenderContext& m_context;
    const RenderSettings& m_settings;
    AreaLights m_lights;
    PunctualLights m_punctual;
    Environment m_environment;
    float m_offset;
};

// One sample pass's paths between passes.
struct SampleState {
    std::vector<PathState> paths;              // by pixel
    std::vector<uint32_t> active;              // the live paths' pixels, in order
    std::vector<BvhTraversalRay> rays;         // their rays to trace next
    std::vector<BvhTraversalRay> shadow_rays;  // this bounce's shadow rays, in path order
    std::vector<uint32_t> shadow_paths;
    std::vector<glm::vec3> shadow_light;  // the light each adds when unoccluded
};

// Traces one sample's rays of `bounce`, shades the hits, and keeps the shadow rays and the
// continuation rays (compacted in path order) for the next passes.
void shade_pass(RayTracer& tracer, const PathTracer& shader, const FrameRender& frame,
                const RenderContext& context, SampleState& sample, int s, RayType type,
                int bounce) {
    const auto& hits = tracer.trace(sample.rays, sample.active, type, bounce).hits;
    std::vector<VertexOutput> outputs(sample.active.size());
    traversal::parallel_for(sample.active.size(), context.threads, 64, [&](size_t j) {
        outputs[j] = shader.shade(sample.paths[sample.active[j]], frame.key_pixel(sample.active[j]),
                                  s, bounce, sample.rays[j], hits[j]);
    });
    std::vector<BvhTraversalRay> next_rays;
    std::vector<uint32_t> next_pixels;
    uint64_t range_fetches = 0;
    for (size_t j = 0; j < sample.active.size(); ++j) {
        range_fetches += outputs[j].range_fetch;
        for (int k = 0; k < outputs[j].shadows; ++k) {
            sample.shadow_rays.push_back(outputs[j].shadow_rays[k]);
            sample.shadow_paths.push_back(sample.active[j]);
            sample.shadow_light.push_back(outputs[j].light_contributions[k]);
        }
        if (outputs[j].next) {
            next_rays.push_back(outputs[j].next_ray);
            next_pixels.push_back(sample.active[j]);
        }
    }
    tracer.add_range_fetches(type, bounce, range_fetches);
    sample.rays = std::move(next_rays);
    sample.active = std::move(next_pixels);
}

}  // namespace

RenderResult render_pt_frame(const RenderContext& context, const RenderSettings& settings,
                             const ProgressFn& progress, const traversal::DensityPlan* tiles) {
    FrameRender frame(context, settings, tiles);
    RayTracer& tracer = frame.tracer();
    const size_t pixel_count = frame.pixel_count();
    const PathTracer shader(context, settings);
    // Every sample's paths advance bounce by bounce, so that each pass (the bounce's rays,
    // then its shadow rays) is traced for all samples before the next pass: one dispatch each.
    std::vector<SampleState> samples(static_cast<size_t>(settings.spp));
    for (int s = 0; s < settings.spp; ++s) {
        SampleState& sample = samples[static_cast<size_t>(s)];
        sample.paths.resize(pixel_count);
        sample.active.resize(pixel_count);
        for (size_t i = 0; i < pixel_count; ++i) sample.active[i] = static_cast<uint32_t>(i);
        sample.rays = frame.camera_rays(s);
    }
    auto any_active = [&] {
        return std::any_of(samples.begin(), samples.end(),
                           [](const SampleState& sample) { return !sample.active.empty(); });
    };
    for (int bounce = 0; any_active(); ++bounce) {
        const RayType type = bounce == 0 ? RayType::kCamera : RayType::kBounce;
        for (int s = 0; s < settings.spp; ++s) {
            SampleState& sample = samples[static_cast<size_t>(s)];
            if (!sample.active.empty())
                shade_pass(tracer, shader, frame, context, sample, s, type, bounce);
            if (bounce == 0 && progress) progress(s + 1, settings.spp);
        }
        for (SampleState& sample : samples) {
            const auto& shadow_hits =
                tracer.trace(sample.shadow_rays, sample.shadow_paths, RayType::kShadow, bounce)
                    .hits;
            for (size_t k = 0; k < sample.shadow_rays.size(); ++k) {
                if (shadow_hits[k].kind == BVH_HIT_NONE)
                    sample.paths[sample.shadow_paths[k]].radiance += sample.shadow_light[k];
            }
            sample.shadow_rays.clear();
            sample.shadow_paths.clear();
            sample.shadow_light.clear();
        }
    }
    std::vector<glm::dvec3> sum(pixel_count, glm::dvec3(0.0));
    for (const SampleState& sample : samples)
        for (size_t i = 0; i < pixel_count; ++i) sum[i] += glm::dvec3(sample.paths[i].radiance);
    Image image = frame.blank_image();
    for (size_t i = 0; i < pixel_count; ++i)
        image.pixels[i] = glm::vec3(sum[i] / static_cast<double>(settings.spp));
    return frame.finish(std::move(image));
}

}  // namespace bvhsim::render
