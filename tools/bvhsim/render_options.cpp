#include "render_options.h"

#include "ray_options.h"
#include "timing_setup.h"

#include "bvhsim/render/render_report.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace bvhsim::cli {

void add_render_options(OptionParser& options) {
    options.value("spp", "N", "samples per pixel", "4");
    add_ray_options(options, {.ao_rays = "4"});
    options
        .value("small-angle", "D", "theta_delta after the first diffuse bounce, degrees (pt)", "3")
        .value("max-bounces", "N", "path vertices after the camera hit (pt)", "4")
        .value("rr-start", "N", "Russian roulette from this bounce on (pt)", "3")
        .value("specular-roughness", "R",
               "GGX samples below this roughness are specular bounces: they keep the cone (pt)",
               "0.3")
        .value("shadow-cone", "C",
               "next-event shadow rays: exact, or deeper (from the second vertex on they "
               "inherit the path's cone) (pt)",
               "exact")
        .value("environment", "E",
               "what escaped rays gather (pt): auto (none when the scene has a light, else the "
               "default sky uniform:1,1,1 with a warning), none, uniform:R,G,B, or a lat-long "
               ".hdr/.exr image",
               "auto")
        .flag("area-weighted", "pick proxy triangles by area instead of uniformly (pt)");
    add_timing_options(options, true);
    add_density_option(options);
}

void add_lod_policy_option(OptionParser& options) {
    options.value("lod-policy", "P",
                  "LOD acceptance policy: paper, dither[:spread=S], distance[:at=entry|exit], "
                  "coverage[:miss=pass|descend] (docs/lod_policies.md)",
                  "paper");
}

traversal::AcceptPolicy lod_policy_from(const OptionParser& options) {
    try {
        return traversal::parse_accept_policy(options.get("lod-policy"));
    } catch (const std::invalid_argument& error) {
        throw UsageError(std::string("--lod-policy: ") + error.what());
    }
}

render::RenderSettings render_settings_from(const OptionParser& options) {
    render::RenderSettings s;
    const RayOptions rays = ray_options_from(options);
    s.width = rays.width;
    s.height = rays.height;
    s.seed = rays.seed;
    s.ao_rays = rays.ao_rays;
    s.spp = static_cast<int>(options.get_int_in("spp", 1, 65536));
    s.max_bounces = static_cast<int>(options.get_int_in("max-bounces", 0, 64));
    s.rr_start_bounce = static_cast<int>(options.get_int_in("rr-start", 0, 1000));
    s.policy.small_angle_degrees = static_cast<float>(options.get_double("small-angle"));
    s.specular_roughness = static_cast<float>(options.get_double("specular-roughness"));
    if (!(s.specular_roughness >= 0.0f && s.specular_roughness <= 1.0f))
        throw UsageError("--specular-roughness must be in [0, 1]");
    s.area_weighted = options.flag_set("area-weighted");
    try {
        s.shadow_cone = render::parse_shadow_cone(options.get("shadow-cone"));
    } catch (const std::invalid_argument& error) {
        throw UsageError(std::string("--shadow-cone: ") + error.what());
    }
    try {
        s.environment = render::parse_environment(options.get("environment"));
    } catch (const std::invalid_argument& error) {
        throw UsageError(error.what());
    }
    try {
        traversal::check_policy(s.policy);
    } catch (const std::invalid_argument& error) {
        throw UsageError(std::string("--small-angle: ") + error.what());
    }
    return s;
}

render::RenderSettings lone_render_settings_from(const OptionParser& options) {
    render::RenderSettings settings = render_settings_from(options);
    try {
        settings.mode = render::parse_mode(options.get("mode"));
        settings.policy.angle_degrees = static_cast<float>(options.get_double("angle"));
        traversal::check_policy(settings.policy);
        settings.policy.accept = lod_policy_from(options);
    } catch (const std::invalid_argument& error) {
        throw UsageError(error.what());
    }
    resolve_ao_length(options.get("ao-length"), 1.0f);  // validates before any work
    return settings;
}

void settle_for_scene(render::RenderSettings& settings, const OptionParser& options,
                      const render::RenderSession& session) {
    settings.ao_length = resolve_ao_length(options.get("ao-length"), session.prepared.size);
    const bool lit = scene::has_light(session.prepared.scene);
    settings.environment = render::resolve_environment(settings.environment, lit);
    if (settings.mode == render::RenderMode::kPt && settings.environment.default_sky)
        std::fprintf(stderr, "bvhsim render: warning: %s\n",
                     render::default_sky_warning(options.get("scene")).c_str());
}

}  // namespace bvhsim::cli
