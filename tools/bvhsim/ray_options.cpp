#include "ray_options.h"

#include <algorithm>
#include <cstdio>

#include "bvhsim/traversal/traversal_backend.h"

namespace bvhsim::cli {

void add_ray_options(OptionParser& options, const RayOptionDefaults& defaults) {
    options.value("size", "WxH", "image size in pixels (one camera ray per pixel)", "320x180")
        .value("seed", "N", "random seed", "1")
        .value("ao-rays", "N", "AO rays per camera hit", defaults.ao_rays)
        .value("backend", "B", "traversal backend: cpu or opencl", "cpu")
        .value("threads", "N", "cpu threads (0 = all cores)", "0");
}

void parse_image_size(const std::string& text, int& width, int& height) {
    char tail = 0;
    if (std::sscanf(text.c_str(), "%dx%d%c", &width, &height, &tail) != 2 || width <= 0 ||
        height <= 0 || width > 16384 || height > 16384)
        throw UsageError("--size expects WxH with sizes in 1..16384, got '" + text + "'");
}

unsigned threads_from(const OptionParser& options) {
    return static_cast<unsigned>(options.get_int_in("threads", 0, 1024));
}

RayOptions ray_options_from(const OptionParser& options) {
    RayOptions out;
    parse_image_size(options.get("size"), out.width, out.height);
    out.seed = static_cast<uint32_t>(options.get_int_in("seed", 0, 0xffffffffLL));
    out.ao_rays = static_cast<int>(options.get_int_in("ao-rays", 1, 1024));
    out.backend = options.get("backend");
    const auto names = traversal::backend_names();
    if (std::find(names.begin(), names.end(), out.backend) == names.end())
        throw UsageError("--backend must be cpu or opencl, got '" + out.backend + "'");
    out.threads = threads_from(options);
    return out;
}

}  // namespace bvhsim::cli
