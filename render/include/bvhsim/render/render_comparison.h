// render_comparison.h: what one comparison's report is made of: the exact, LOD and
// noise-floor renders of one scene and view, their settings, and (optionally) the converged
// reference and the sensitivity variants they were timed with.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bvhsim/render/reference_report.h"
#include "bvhsim/render/renderers.h"

namespace bvhsim::render {

struct RenderComparison {
    std::string scene;
    size_t triangles = 0;
    std::string backend;
    RenderSettings settings;  ///< of the LOD render (exact = the same at T = 0)
    uint32_t noise_seed = 0;
    const RenderResult* exact = nullptr;
    const RenderResult* lod = nullptr;
    const RenderResult* noise = nullptr;
    size_t area_sampler_bytes = 0;  ///< memory of the area-weighted sampler, 0 when unused
    nlohmann::ordered_json view;    ///< {name, eye, target, fov_degrees}; null: not written
    /// With a converged reference: its errors join the stats (render/reference_report.h).
    const ReferenceInputs* reference = nullptr;
    /// The variants exact and lod were also timed with (their sensitivity_cycles), or null.
    const std::vector<timing::SensitivityVariant>* sensitivity = nullptr;
    /// What lights the scene (stats.json "lights"): its placed KHR_lights_punctual lights and
    /// its emissive triangles.
    size_t punctual_lights = 0, emissive_triangles = 0;
    std::string bvh_format = "radv";  ///< bvh::format_name of the node image
};

}  // namespace bvhsim::render
