// render_images.h: the image files of a render directory (docs/cli.md): the exact, LOD and
// noise-floor renders (linear EXR and sRGB PNG), the difference pictures, the node-visit
// heatmaps on one scale shared by exact and LOD, and with a converged reference its images.
// Writing them is the report's first step; FLIP then runs on the files (flip_metric.h).
#pragma once

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "bvhsim/render/flip_metric.h"
#include "bvhsim/render/render_comparison.h"

namespace bvhsim::render {

struct RenderImages {
    nlohmann::ordered_json files = nlohmann::ordered_json::object();  ///< stats.json "images"
    double box_scale = 0.0;  ///< box instructions per pixel at the heatmaps' full scale
    double tri_scale = 0.0;  ///< triangle instructions per pixel at full scale
    /// FLIP of LOD and noise floor against exact, then (with a reference) of every test image
    /// against the reference: flip_jobs' input.
    std::vector<FlipJob> flip_jobs;
};

/// Writes the image files into `dir` (an existing folder). Refuses (BlackImageError) before
/// any file is written when the exact render or the reference is black.
RenderImages write_render_images(const RenderComparison& comparison,
                                 const std::filesystem::path& dir);

/// Once FLIP ran (`first` is the result of the first job): "images" gains its error maps, and
/// with a reference the reference's files.
void add_flip_maps(RenderImages& images, const FlipResult& first, bool with_reference);

}  // namespace bvhsim::render
