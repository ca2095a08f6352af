#include "render_options.h"

#include "timing_setup.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace bvhsim::cli {

void add_render_options(OptionParser& options) {
    options.value("spp", "N", "samples per pixel", "4")
        .value("size", "WxH", "image size in pixels", "320x180")
        .value("seed", "N", "random seed (the noise floor uses another one)", "1")
        .value("small-angle", "D", "theta_delta after the first diffuse bounce, degrees (pt)", "3")
        .value("ao-rays", "N", "AO rays per camera hit (ao)", "4")
        .value("max-bounces", "N", "path vertices after the camera hit (pt)", "4")
        .value("rr-start", "N", "Russian roulette from this bounce on (pt)", "3")
        .value("specular-roughness", "R",
               "GGX samples below this roughness are specular bounces: they keep the cone (pt)",
               "0.3")
        .value("backend", "B", "traversal backend: cpu or opencl", "cpu")
        .value("threads", "N", "cpu threads for traversal and shading (0 = all cores)", "0")
        .value("shadow-cone", "C",
               "next-event shadow rays: exact, or deeper (from the second vertex on they "
               "inherit the path's cone) (pt)",
               "exact")
        .flag("area-weighted", "pick proxy triangles by area instead of uniformly (pt)");
    add_timing_options(options, true);
}

void parse_image_size(const std::string& text, int& width, int& height) {
    char tail = 0;
    if (std::sscanf(text.c_str(), "%dx%d%c", &width, &height, &tail) != 2 || width <= 0 ||
        height <= 0 || width > 16384 || height > 16384)
        throw UsageError("--size expects WxH with sizes in 1..16384, got '" + text + "'");
}

render::RenderSettings render_settings_from(const OptionParser& options) {
    render::RenderSettings s;
    parse_image_size(options.get("size"), s.width, s.height);
    s.spp = static_cast<int>(options.get_int_in("spp", 1, 65536));
    s.seed = static_cast<uint32_t>(options.get_int_in("seed", 0, 0xffffffffLL));
    s.ao_rays = static_cast<int>(options.get_int_in("ao-rays", 1, 1024));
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
        lod::check_policy(s.policy);
    } catch (const std::invalid_argument& error) {
        throw UsageError(std::string("--small-angle: ") + error.what());
    }
    return s;
}

}  // namespace bvhsim::cli
