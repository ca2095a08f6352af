#include "isa_vector_json.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "bvhsim/isa/half.h"

namespace bvhsim::cli {
namespace {

// float as the number type: nlohmann's lexer then converts decimals with strtof, so "0.1"
// is the nearest binary32, not a double rounded twice.
using Json = nlohmann::basic_json<std::map, std::vector, std::string, bool, std::int64_t,
                                  std::uint64_t, float>;

[[noreturn]] void fail(const std::string& what) {
    throw std::invalid_argument(what);
}

void check_keys(const Json& object, const std::string& where,
                const std::set<std::string>& allowed) {
    if (!object.is_object()) fail(where + " must be an object");
    for (const auto& item : object.items())
        if (!allowed.count(item.key())) fail("unknown key '" + item.key() + "' in " + where);
}

uint32_t parse_hex(const std::string& text, const std::string& where, uint64_t max) {
    if (text.size() < 3 || (text.substr(0, 2) != "0x" && text.substr(0, 2) != "0X"))
        fail(where + ": expected a number or a \"0x...\" hex string, got \"" + text + "\"");
    char* end = nullptr;
    errno = 0;
    const unsigned long long value = std::strtoull(text.c_str() + 2, &end, 16);
    if (*end != '\0' || errno != 0 || value > max) fail(where + ": bad hex value \"" + text + "\"");
    return static_cast<uint32_t>(value);
}

uint32_t to_u32(const Json& value, const std::string& where, uint64_t max = 0xffffffffu) {
    if (value.is_string()) return parse_hex(value.get<std::string>(), where, max);
    if (value.is_number_unsigned() && value.get<uint64_t>() <= max) return value.get<uint32_t>();
    if (value.is_number_integer() && value.get<int64_t>() >= 0 &&
        static_cast<uint64_t>(value.get<int64_t>()) <= max)
        return static_cast<uint32_t>(value.get<int64_t>());
    fail(where + ": expected an unsigned integer up to " + std::to_string(max));
}

float to_f32(const Json& value, const std::string& where) {
    if (value.is_string()) {
        const std::string text = value.get<std::string>();
        if (text == "inf" || text == "+inf") return INFINITY;
        if (text == "-inf") return -INFINITY;
        if (text == "nan") return NAN;
        return bvh_as_f32(parse_hex(text, where, 0xffffffffu));
    }
    if (value.is_number_float()) return value.get<float>();
    if (value.is_number_integer()) return static_cast<float>(value.get<int64_t>());
    if (value.is_number_unsigned()) return static_cast<float>(value.get<uint64_t>());
    fail(where + ": expected a number or a \"0x...\" bit pattern");
}

void to_vec3(const Json& value, const std::string& where, float out[3]) {
    if (!value.is_array() || value.size() != 3) fail(where + " must be an array of 3 numbers");
    for (int a = 0; a < 3; ++a) out[a] = to_f32(value[a], where + "[" + std::to_string(a) + "]");
}

const Json& required(const Json& object, const std::string& key, const std::string& where) {
    auto it = object.find(key);
    if (it == object.end()) fail(where + " needs \"" + key + "\"");
    return *it;
}

// A box node's "children", "min" and "max": four of each.
struct BoxArrays {
    const Json& children;
    const Json& mins;
    const Json& maxs;
};
BoxArrays box_arrays(const Json& node, const std::string& kind) {
    const std::string what = kind + " node";
    BoxArrays arrays{required(node, "children", what), required(node, "min", what),
                     required(node, "max", what)};
    for (const Json* array : {&arrays.children, &arrays.mins, &arrays.maxs})
        if (!array->is_array() || array->size() != 4)
            fail(what + " needs 4 children, 4 min and 4 max");
    return arrays;
}

std::vector<uint32_t> parse_box32(const Json& node) {
    check_keys(node, "node", {"type", "children", "min", "max", "first", "count", "emissive_mask"});
    BvhBox32Node box{};
    const auto [children, mins, maxs] = box_arrays(node, "box32");
    for (int i = 0; i < 4; ++i) {
        const std::string slot = "[" + std::to_string(i) + "]";
        box.child[i] = to_u32(children[i], "children" + slot);
        to_vec3(mins[i], "min" + slot, &box.bounds[i][0]);
        to_vec3(maxs[i], "max" + slot, &box.bounds[i][3]);
    }
    box.first_triangle = node.contains("first") ? to_u32(node["first"], "first") : 0u;
    box.triangle_count = node.contains("count") ? to_u32(node["count"], "count") : 0u;
    box.emissive_mask =
        node.contains("emissive_mask") ? to_u32(node["emissive_mask"], "emissive_mask", 0xff) : 0u;
    std::vector<uint32_t> words(BVH_BOX32_WORDS);
    std::memcpy(words.data(), &box, sizeof box);
    return words;
}

// A box16 bound: a half bit pattern string ("0x3c00"), or a float rounded outward.
uint32_t to_half(const Json& value, const std::string& where, isa::HalfRounding rounding) {
    if (value.is_string() && value.get<std::string>().size() <= 6 &&
        value.get<std::string>().rfind("0x", 0) == 0)
        return parse_hex(value.get<std::string>(), where, 0xffff);
    return isa::float_to_half(to_f32(value, where), rounding);
}

std::vector<uint32_t> parse_box16(const Json& node) {
    check_keys(node, "node", {"type", "children", "min", "max"});
    BvhBox16Node box{};
    const auto [children, mins, maxs] = box_arrays(node, "box16");
    for (int i = 0; i < 4; ++i) {
        const std::string slot = "[" + std::to_string(i) + "]";
        box.child[i] = to_u32(children[i], "children" + slot);
        uint32_t halves[6];
        for (int a = 0; a < 3; ++a) {
            if (!mins[i].is_array() || mins[i].size() != 3 || !maxs[i].is_array() ||
                maxs[i].size() != 3)
                fail("min" + slot + " and max" + slot + " must be arrays of 3");
            halves[a] = to_half(mins[i][a], "min" + slot, isa::HalfRounding::kDown);
            halves[3 + a] = to_half(maxs[i][a], "max" + slot, isa::HalfRounding::kUp);
        }
        for (int k = 0; k < 3; ++k) box.bounds[i][k] = halves[2 * k] | (halves[2 * k + 1] << 16);
    }
    std::vector<uint32_t> words(BVH_BOX16_WORDS);
    std::memcpy(words.data(), &box, sizeof box);
    return words;
}

std::vector<uint32_t> parse_triangle(const Json& node) {
    check_keys(node, "node", {"type", "v", "prim", "id"});
    BvhTriangleNode triangle{};
    const Json& vertices = required(node, "v", "triangle node");
    if (!vertices.is_array() || vertices.size() < 3 || vertices.size() > 5)
        fail("triangle node needs 3 to 5 vertices in \"v\"");
    for (size_t k = 0; k < vertices.size(); ++k)
        to_vec3(vertices[k], "v[" + std::to_string(k) + "]", triangle.v[k]);
    triangle.triangle_id =
        node.contains("id") ? to_u32(node["id"], "id") : BVH_TRIANGLE_ID_IDENTITY;
    std::vector<uint32_t> words(BVH_TRIANGLE_WORDS);
    std::memcpy(words.data(), &triangle, sizeof triangle);
    if (node.contains("prim")) words[BVH_TRIANGLE_PRIMITIVE_WORD] = to_u32(node["prim"], "prim");
    return words;
}

std::vector<uint32_t> parse_node(const Json& node) {
    if (!node.is_object()) fail("\"node\" must be an object");
    const std::string type = required(node, "type", "node").is_string()
                                 ? node["type"].get<std::string>()
                                 : std::string("?");
    if (type == "box32") return parse_box32(node);
    if (type == "box16") return parse_box16(node);
    if (type == "triangle") return parse_triangle(node);
    fail("node type must be \"box32\", \"box16\" or \"triangle\", got \"" + type + "\"");
}

BvhRay parse_ray(const Json& ray) {
    check_keys(ray, "ray", {"origin", "dir", "inv_dir", "extent"});
    BvhRay out{};
    to_vec3(required(ray, "origin", "ray"), "ray.origin", out.origin);
    to_vec3(required(ray, "dir", "ray"), "ray.dir", out.dir);
    if (ray.contains("inv_dir")) {
        to_vec3(ray["inv_dir"], "ray.inv_dir", out.inv_dir);
    } else {
        for (int a = 0; a < 3; ++a) out.inv_dir[a] = 1.0f / out.dir[a];  // docs/cli.md default
    }
    out.extent = to_f32(required(ray, "extent", "ray"), "ray.extent");
    return out;
}

// With "a16": true the direction operands travel as fp16 (RDNA2 dense packing, §2.2): round
// each to nearest even, pack the VGPRs, and decode them as the instruction does.
BvhRay apply_a16(uint32_t node_pointer, const BvhRay& ray) {
    uint32_t vgprs[BVH_VGPRS_A16] = {node_pointer, bvh_as_u32(ray.extent)};
    uint32_t halves[6];
    for (int a = 0; a < 3; ++a) {
        vgprs[2 + a] = bvh_as_u32(ray.origin[a]);
        halves[a] = isa::float_to_half(ray.dir[a], isa::HalfRounding::kNearestEven);
        halves[3 + a] = isa::float_to_half(ray.inv_dir[a], isa::HalfRounding::kNearestEven);
    }
    for (int k = 0; k < 3; ++k) vgprs[5 + k] = halves[2 * k] | (halves[2 * k + 1] << 16);
    return isa::decode_vgprs(vgprs, true).ray;
}

BvhDescriptor parse_descriptor(const Json& line, size_t memory_words) {
    BvhDescriptor desc = bvh_descriptor_default(memory_words / 16 - 1);
    if (line.contains("tsharp")) {
        const Json& words = line["tsharp"];
        if (!words.is_array() || words.size() != 4) fail("\"tsharp\" must be 4 dwords");
        isa::Words4 raw{};
        for (int i = 0; i < 4; ++i) raw[i] = to_u32(words[i], "tsharp[" + std::to_string(i) + "]");
        desc = isa::decode_descriptor(raw);
    }
    if (line.contains("desc")) {
        const Json& d = line["desc"];
        check_keys(d, "desc", {"box_grow", "box_sort", "return_mode", "size"});
        if (d.contains("box_grow")) desc.box_grow = to_u32(d["box_grow"], "desc.box_grow", 255);
        if (d.contains("box_sort")) desc.box_sort = to_u32(d["box_sort"], "desc.box_sort", 1);
        if (d.contains("return_mode"))
            desc.triangle_return_mode = to_u32(d["return_mode"], "desc.return_mode", 1);
        if (d.contains("size")) desc.size = to_u32(d["size"], "desc.size");
    }
    return desc;
}

}  // namespace

IsaVector parse_isa_vector(std::string_view text) {
    Json line;
    try {
        line = Json::parse(text);
    } catch (const nlohmann::json::exception& error) {
        // parse_error, and out_of_range for a number beyond every number type (found by
        // fuzz_isa_vector: fuzz/corpus/isa_vector/crash_number_overflow).
        fail(std::string("not valid JSON: ") + error.what());
    }
    check_keys(line, "the line",
               {"node_ptr", "node", "ray", "desc", "tsharp", "lod", "a16", "model", "comment"});
    IsaVector vector;
    vector.memory = parse_node(required(line, "node", "the line"));
    vector.operands.node_pointer = to_u32(required(line, "node_ptr", "the line"), "node_ptr");
    vector.operands.ray = parse_ray(required(line, "ray", "the line"));
    if (line.contains("a16")) {
        if (!line["a16"].is_boolean()) fail("\"a16\" must be true or false");
        if (line["a16"].get<bool>())
            vector.operands.ray = apply_a16(vector.operands.node_pointer, vector.operands.ray);
    }
    vector.descriptor = parse_descriptor(line, vector.memory.size());
    if (line.contains("lod")) {
        check_keys(line["lod"], "lod", {"tan", "width"});
        vector.lod = BvhLodOperands{to_f32(required(line["lod"], "tan", "lod"), "lod.tan"),
                                    to_f32(required(line["lod"], "width", "lod"), "lod.width"),
                                    BVH_LOD_POLICY_PAPER, 0.0f, 0u};
    }
    if (line.contains("model")) {
        check_keys(line["model"], "model", {"triangle_test"});
        const Json& test = line["model"].value("triangle_test", Json("emulation"));
        if (test == "watertight")
            vector.options.triangle_test = isa::TriangleTest::kWatertight;
        else if (test != "emulation")
            fail("model.triangle_test must be \"emulation\" or \"watertight\"");
    }
    return vector;
}

isa::InstructionResult evaluate(const IsaVector& vector) {
    if (vector.lod)
        return isa::image_bvh_intersect_ray_lod(vector.memory, vector.descriptor, vector.operands,
                                                *vector.lod, vector.options);
    return isa::image_bvh_intersect_ray(vector.memory, vector.descriptor, vector.operands,
                                        vector.options);
}

namespace {

std::string hex(uint32_t word) {
    char text[11];
    std::snprintf(text, sizeof text, "0x%08x", word);
    return text;
}

nlohmann::ordered_json decode_box(const isa::InstructionResult& r, bool lod) {
    nlohmann::ordered_json children = nlohmann::ordered_json::array();
    for (int i = 0; i < 4; ++i) {
        if (r.result[i] == BVH_INVALID_NODE) continue;
        nlohmann::ordered_json child = {{"node_ptr", hex(r.result[i])}};
        if (lod) {
            child["accept"] = bvh_approx_accepted(r.approx[i]) != 0;
            child["axis"] = std::string(1, "xyz-"[bvh_approx_axis(r.approx[i])]);
            child["distance"] = bvh_approx_distance(r.approx[i]);
        }
        children.push_back(child);
    }
    return {{"children", children}};
}

nlohmann::ordered_json decode_triangle(const IsaVector& vector, const isa::InstructionResult& r) {
    const float t_num = bvh_as_f32(r.result[0]), t_den = bvh_as_f32(r.result[1]);
    const float t = t_num / t_den;
    // As a shader reads it: t = t_num / t_den within [0, ray_extent] (§7.1).
    nlohmann::ordered_json out = {
        {"hit", std::isfinite(t) && t >= 0.0f && t <= vector.operands.ray.extent},
        {"front_face", (r.result[1] >> 31) == 0}};
    if (std::isfinite(t)) out["t"] = t;
    if (vector.descriptor.triangle_return_mode && std::isfinite(t)) {
        out["i"] = bvh_as_f32(r.result[2]) / t_den;
        out["j"] = bvh_as_f32(r.result[3]) / t_den;
    }
    return out;
}

}  // namespace

std::string format_isa_result(const IsaVector& vector, const isa::InstructionResult& result,
                              bool decode) {
    nlohmann::ordered_json out;
    out["result"] = nlohmann::ordered_json::array();
    out["approx"] = nlohmann::ordered_json::array();
    for (int i = 0; i < 4; ++i) {
        out["result"].push_back(hex(result.result[i]));
        out["approx"].push_back(hex(result.approx[i]));
    }
    if (decode) {
        const uint32_t type = bvh_node_type(vector.operands.node_pointer);
        if (type >= BVH_NODE_USER_0)
            out["decoded"] = {{"note", "user node: the instruction returns all ones"}};
        else if (bvh_is_box_type(type))
            out["decoded"] = decode_box(result, vector.lod.has_value());
        else
            out["decoded"] = decode_triangle(vector, result);
    }
    return out.dump();
}

std::string format_isa_error(const std::string& reason) {
    return nlohmann::ordered_json{{"error", reason}}.dump();
}

}  // namespace bvhsim::cli
