// ray_options.h: the options every command that traces rays shares, declared once: the image
// (one camera ray per pixel), the random seed, the AO rays per camera hit, the traversal
// backend and its threads. A command picks only its defaults (a render takes 4 AO rays per
// hit, a workload 1); the checks and messages are the same everywhere.
#pragma once

#include <cstdint>
#include <string>

#include "cli_args.h"

namespace bvhsim::cli {

/// The defaults a command gives its ray options.
struct RayOptionDefaults {
    std::string ao_rays = "1";  ///< --ao-rays: AO rays per camera hit
};

/// Declares --size, --seed, --ao-rays, --backend and --threads.
void add_ray_options(OptionParser& options, const RayOptionDefaults& defaults = {});

struct RayOptions {
    int width = 0, height = 0;
    uint32_t seed = 1;
    int ao_rays = 1;
    std::string backend;
    unsigned threads = 0;  ///< 0: all cores
};

/// Reads and checks them; throws UsageError for a value out of range or an unknown backend.
RayOptions ray_options_from(const OptionParser& options);

/// --threads (0 = all cores) in 0..1024, the one check every command with a --threads uses.
unsigned threads_from(const OptionParser& options);

/// "WxH" -> sizes; throws UsageError.
void parse_image_size(const std::string& text, int& width, int& height);

}  // namespace bvhsim::cli
