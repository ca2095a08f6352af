// node_format.h: which node formats the encoder writes (docs/bvh_formats.md).
//
//   radv    what Mesa RADV writes on RDNA2: box32 nodes, one triangle per triangle node
//           (src/amd/vulkan/bvh/encode.comp). bvhsim's original output, bit for bit.
//   amdvlk  what AMD's gpurt writes for AMDVLK since its 2024.Q4 release: box nodes as box16
//           by the Mixed rule at a surface-area ratio of 1.1 (xgl icd/settings/settings_xgl.json,
//           gpurt src/gpurtBvhBuilder.cpp), two triangles that share an edge in one triangle
//           node, a triangle's vertices rotated where the shared edge needs it (gpurt's pair
//           compression), and box nodes filled by the dense collapse.
//
// The finer settings (box16 mode, Mixed threshold, pairs) can be set one by one; a format
// that is neither preset is named by its settings (format_name).
#pragma once

#include <optional>
#include <string>

namespace bvhsim::bvh {

/// gpurt's fp16 box node modes (gpurt gpurt/gpurt.h Fp16BoxNodesInBlasMode).
enum class Box16Mode {
    kNone,   ///< every box node is box32
    kLeaf,   ///< box16 for box nodes whose children are all triangles
    kMixed,  ///< box16 where the fp16 boxes' area stays within threshold x the fp32 boxes'
    kAll,    ///< every box node that may be box16 (see docs/bvh_formats.md)
};

/// How box nodes take their children from the binary BVH (wide_collapse.h).
enum class WideCollapse {
    kWidest,  ///< open the widest inner child until four (RADV's node count)
    kDense,   ///< the children that minimise box bytes plus an area term (fills nodes)
};

struct NodeFormat {
    /// Which box nodes are written as box16 (64 B, fp16 boxes rounded outward).
    Box16Mode box16 = Box16Mode::kNone;
    /// Mixed mode: a box node becomes box16 when the surface area of its box as its fp16
    /// children bound it is at most this times that of its fp32 box (1.1 = xgl's default,
    /// fp16BoxModeMixedSaThreshhold).
    float box16_threshold = 1.1f;
    /// Two edge-sharing triangles share one 64 B triangle node (types 0 and 1), one child slot.
    bool triangle_pairs = false;
    /// Pairs may rotate a triangle's vertices so that the shared edge is the node's V1-V2
    /// (gpurt, RRA): the triangle ID byte restores its barycentrics, and its hit is the same
    /// up to rounding. Without it only pairs that fit unrotated are made (same bits).
    bool rotated_pairs = false;
    WideCollapse collapse = WideCollapse::kWidest;

    bool operator==(const NodeFormat&) const = default;
};

/// The RADV preset (the default everywhere).
inline NodeFormat radv_format() {
    return {};
}
/// The AMDVLK preset: box16 Mixed 1.1, rotated triangle pairs, dense collapse.
inline NodeFormat amdvlk_format() {
    return {Box16Mode::kMixed, 1.1f, true, true, WideCollapse::kDense};
}

/// "radv", "amdvlk", or the settings of any other format ("box16=leaf,pairs=on",
/// "box16=mixed:1.25,pairs=off", "box16=all,pairs=rotated,collapse=dense"; pairs: off, on
/// (unrotated only) or rotated; ",collapse=dense" only when dense).
std::string format_name(const NodeFormat& format);
/// "off", "on" (unrotated pairs) or "rotated": the format's pairs.
std::string pairs_name(const NodeFormat& format);
/// Sets the format's pairs from pairs_name's words; false (format unchanged) for another word.
bool set_pairs(NodeFormat& format, const std::string& name);
/// "none", "leaf", "mixed", "all".
std::string box16_mode_name(Box16Mode mode);
/// The inverse of box16_mode_name; nullopt for another word.
std::optional<Box16Mode> parse_box16_mode(const std::string& name);
/// "radv" or "amdvlk" -> the preset; nullopt for another word.
std::optional<NodeFormat> preset_format(const std::string& name);
/// The inverse of format_name (presets and settings names); nullopt when `name` is neither.
std::optional<NodeFormat> parse_format_name(const std::string& name);

}  // namespace bvhsim::bvh
