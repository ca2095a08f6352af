// node_format.h: which node formats the encoder writes (docs/bvh_formats.md).
//
//   radv    what Mesa RADV writes on RDNA2: box32 nodes, one triangle per triangle node
//           (src/amd/vulkan/bvh/encode.comp). bvhsim's original output, bit for bit.
//   amdvlk  what AMD's gpurt writes for AMDVLK since its 2024.Q4 release: box nodes as box16
//           by the Mixed rule at a surface-area ratio of 1.1 (xgl icd/settings/settings_xgl.json,
//           gpurt src/gpurtBvhBuilder.cpp), and two triangles that share an edge in one triangle
//           node (gpurt's pair compression).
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

struct NodeFormat {
    /// Which box nodes are written as box16 (64 B, fp16 boxes rounded outward).
    Box16Mode box16 = Box16Mode::kNone;
    /// Mixed mode: a box node becomes box16 when the surface area of its box as its fp16
    /// children bound it is at most this times that of its fp32 box (1.1 = xgl's default,
    /// fp16BoxModeMixedSaThreshhold).
    float box16_threshold = 1.1f;
    /// Two edge-sharing sibling triangles share one 64 B triangle node (types 0 and 1).
    bool triangle_pairs = false;

    bool operator==(const NodeFormat&) const = default;
};

/// The RADV preset (the default everywhere).
inline NodeFormat radv_format() {
    return {};
}
/// The AMDVLK preset: box16 Mixed 1.1 and triangle pairs.
inline NodeFormat amdvlk_format() {
    return {Box16Mode::kMixed, 1.1f, true};
}

/// "radv", "amdvlk", or the settings of any other format ("box16=leaf,pairs=on",
/// "box16=mixed:1.25,pairs=off").
std::string format_name(const NodeFormat& format);
/// "none", "leaf", "mixed", "all".
std::string box16_mode_name(Box16Mode mode);
/// The inverse of box16_mode_name; nullopt for another word.
std::optional<Box16Mode> parse_box16_mode(const std::string& name);
/// "radv" or "amdvlk" -> the preset; nullopt for another word.
std::optional<NodeFormat> preset_format(const std::string& name);
/// The inverse of format_name (presets and settings names); nullopt when `name` is neither.
std::optional<NodeFormat> parse_format_name(const std::string& name);

}  // namespace bvhsim::bvh
