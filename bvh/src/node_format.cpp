// node_format.cpp: see node_format.h.
#include "bvhsim/bvh/node_format.h"

#include <cstdlib>
#include <sstream>

namespace bvhsim::bvh {

std::string box16_mode_name(Box16Mode mode) {
    switch (mode) {
        case Box16Mode::kNone:
            return "none";
        case Box16Mode::kLeaf:
            return "leaf";
        case Box16Mode::kMixed:
            return "mixed";
        case Box16Mode::kAll:
            return "all";
    }
    return "none";
}

std::optional<Box16Mode> parse_box16_mode(const std::string& name) {
    for (Box16Mode mode : {Box16Mode::kNone, Box16Mode::kLeaf, Box16Mode::kMixed, Box16Mode::kAll})
        if (box16_mode_name(mode) == name) return mode;
    return std::nullopt;
}

std::optional<NodeFormat> preset_format(const std::string& name) {
    if (name == "radv") return radv_format();
    if (name == "amdvlk") return amdvlk_format();
    return std::nullopt;
}

std::string pairs_name(const NodeFormat& format) {
    if (!format.triangle_pairs) return "off";
    return format.rotated_pairs ? "rotated" : "on";
}

bool set_pairs(NodeFormat& format, const std::string& name) {
    if (name != "on" && name != "off" && name != "rotated") return false;
    format.triangle_pairs = name != "off";
    format.rotated_pairs = name == "rotated";
    return true;
}

std::string format_name(const NodeFormat& format) {
    if (format == radv_format()) return "radv";
    if (format == amdvlk_format()) return "amdvlk";
    std::ostringstream name;
    name << "box16=" << box16_mode_name(format.box16);
    if (format.box16 == Box16Mode::kMixed) name << ':' << format.box16_threshold;
    name << ",pairs=" << pairs_name(format);
    if (format.collapse == WideCollapse::kDense) name << ",collapse=dense";
    return name.str();
}

std::optional<NodeFormat> parse_format_name(const std::string& name) {
    if (auto preset = preset_format(name)) return preset;
    const std::string::size_type comma = name.find(",pairs=");
    if (name.rfind("box16=", 0) != 0 || comma == std::string::npos) return std::nullopt;
    std::string mode = name.substr(6, comma - 6);
    std::string pairs = name.substr(comma + 7);
    NodeFormat format;
    const std::string::size_type collapse = pairs.find(",collapse=");
    if (collapse != std::string::npos) {
        if (pairs.substr(collapse + 10) != "dense") return std::nullopt;
        format.collapse = WideCollapse::kDense;
        pairs = pairs.substr(0, collapse);
    }
    const std::string::size_type colon = mode.find(':');
    if (colon != std::string::npos) {
        char* end = nullptr;
        const std::string threshold = mode.substr(colon + 1);
        format.box16_threshold = std::strtof(threshold.c_str(), &end);
        if (threshold.empty() || *end != '\0') return std::nullopt;
        mode = mode.substr(0, colon);
    }
    const auto box16 = parse_box16_mode(mode);
    if (!box16 || !set_pairs(format, pairs)) return std::nullopt;
    format.box16 = *box16;
    return format;
}

}  // namespace bvhsim::bvh
