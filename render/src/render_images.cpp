#include "bvhsim/render/render_images.h"

#include <string>
#include <utility>

#include "bvhsim/render/heatmap.h"
#include "bvhsim/render/metrics.h"

namespace bvhsim::render {
namespace fs = std::filesystem;
namespace {

// exact, lod and noise_floor, each as linear EXR and sRGB PNG, and the two difference pictures.
void write_renders(const RenderComparison& c, const fs::path& dir, RenderImages& out) {
    const std::pair<const char*, const RenderResult*> renders[] = {
        {"exact", c.exact}, {"lod", c.lod}, {"noise_floor", c.noise}};
    for (const auto& [name, result] : renders) {
        const std::string base(name);
        write_exr(result->image, (dir / (base + ".exr")).string());
        write_png(result->image, (dir / (base + ".png")).string());
        out.files[base + "_exr"] = base + ".exr";
        out.files[base + "_png"] = base + ".png";
    }
    write_png(difference_image(c.exact->image, c.lod->image), (dir / "difference.png").string(),
              false);
    write_png(difference_image(c.exact->image, c.noise->image),
              (dir / "difference_noise_floor.png").string(), false);
    out.files["difference"] = "difference.png";
    out.files["difference_noise_floor"] = "difference_noise_floor.png";
}

// The box and triangle heatmaps of exact and LOD, on the exact render's scale.
void write_heatmaps(const RenderComparison& c, const fs::path& dir, RenderImages& out) {
    const RenderResult &exact = *c.exact, &lod = *c.lod;
    out.box_scale = heatmap_scale(exact.pixels.box_fetches);
    out.tri_scale = heatmap_scale(exact.pixels.tri_fetches);
    const int w = exact.image.width, h = exact.image.height;
    const struct {
        const char* name;
        const std::vector<uint64_t>& counts;
        double scale;
    } maps[] = {{"heatmap_box_exact", exact.pixels.box_fetches, out.box_scale},
                {"heatmap_box_lod", lod.pixels.box_fetches, out.box_scale},
                {"heatmap_tri_exact", exact.pixels.tri_fetches, out.tri_scale},
                {"heatmap_tri_lod", lod.pixels.tri_fetches, out.tri_scale}};
    for (const auto& map : maps) {
        const std::string file = std::string(map.name) + ".png";
        write_png(heatmap_image(map.counts, w, h, map.scale), (dir / file).string(), false);
        out.files[map.name] = file;
    }
}

}  // namespace

RenderImages write_render_images(const RenderComparison& c, const fs::path& dir) {
    // Errors against a black image mean nothing: refuse before any file is written.
    require_lit(c.exact->image, "exact");
    if (c.reference && c.reference->reference) require_lit(*c.reference->reference, "reference");
    RenderImages images;
    write_renders(c, dir, images);
    write_heatmaps(c, dir, images);
    // LOD and noise floor against exact, with their error maps; then the reference's job.
    images.flip_jobs.push_back({(dir / "exact.png").string(),
                                {(dir / "lod.png").string(), (dir / "noise_floor.png").string()},
                                dir.string(),
                                false});
    if (c.reference) images.flip_jobs.push_back(write_reference_images(*c.reference, dir));
    return images;
}

void add_flip_maps(RenderImages& images, const FlipResult& first, bool with_reference) {
    if (first.warning.empty()) {
        images.files["flip_lod"] = "flip_lod.png";
        images.files["flip_noise_floor"] = "flip_noise_floor.png";
    }
    if (with_reference) {
        images.files["reference_exr"] = "reference.exr";
        images.files["reference_png"] = "reference.png";
    }
}

}  // namespace bvhsim::render
