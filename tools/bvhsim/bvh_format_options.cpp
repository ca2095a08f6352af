#include "bvh_format_options.h"

#include <cmath>

namespace bvhsim::cli {

void add_bvh_format_options(OptionParser& options) {
    options
        .value("bvh-format", "F",
               "node formats: radv (box32, one triangle per node) or amdvlk (box16 mixed 1.1, "
               "rotated triangle pairs, dense collapse)",
               "radv")
        .value("box16", "MODE", "fp16 box nodes: none, leaf, mixed or all (default: the format's)")
        .value("box16-threshold", "X",
               "mixed: fp16 / fp32 child-box surface-area ratio at most X (default 1.1)")
        .value("triangle-pairs", "on|off|rotated",
               "edge-sharing triangles share one triangle node and child slot; rotated: also "
               "where a triangle's vertices must rotate, as gpurt (default: the format's)")
        .value("collapse", "widest|dense",
               "box node children: widest (open the widest child) or dense (fill nodes, fewer "
               "bytes) (default: the format's)");
}

bvh::NodeFormat parse_bvh_format(const std::string& name, const std::string& option) {
    if (auto format = bvh::parse_format_name(name)) return *format;
    throw UsageError(option +
                     " must be radv or amdvlk (or a format name such as "
                     "box16=leaf,pairs=on), not '" +
                     name + "'");
}

bvh::NodeFormat bvh_format_from(const OptionParser& options) {
    const std::string preset = options.get("bvh-format");
    std::optional<bvh::NodeFormat> chosen = bvh::preset_format(preset);
    if (!chosen) throw UsageError("--bvh-format must be radv or amdvlk, not '" + preset + "'");
    bvh::NodeFormat format = *chosen;
    if (options.has("box16")) {
        const auto mode = bvh::parse_box16_mode(options.get("box16"));
        if (!mode) throw UsageError("--box16 must be none, leaf, mixed or all");
        format.box16 = *mode;
    }
    if (options.has("box16-threshold")) {
        const double threshold = options.get_double("box16-threshold");
        if (!(threshold >= 1.0) || !std::isfinite(threshold))
            throw UsageError("--box16-threshold must be a finite ratio of at least 1");
        format.box16_threshold = static_cast<float>(threshold);
    }
    if (options.has("triangle-pairs")) {
        if (!bvh::set_pairs(format, options.get("triangle-pairs")))
            throw UsageError("--triangle-pairs must be on, off or rotated");
    }
    if (options.has("collapse")) {
        const std::string collapse = options.get("collapse");
        if (collapse != "widest" && collapse != "dense")
            throw UsageError("--collapse must be widest or dense");
        format.collapse =
            collapse == "dense" ? bvh::WideCollapse::kDense : bvh::WideCollapse::kWidest;
    }
    return format;
}

}  // namespace bvhsim::cli
