#include "bvhsim/stats/schema.h"

#include <algorithm>
#include <stdexcept>

namespace bvhsim::stats {
namespace {

using Json = nlohmann::ordered_json;

bool has_type(const nlohmann::json& value, const std::string& json_type) {
    if (json_type == "number") return value.is_number();
    if (json_type == "integer") return value.is_number_integer();
    if (json_type == "string") return value.is_string();
    if (json_type == "boolean") return value.is_boolean();
    if (json_type == "array") return value.is_array();
    if (json_type == "object") return value.is_object();
    if (json_type == "scalar") return value.is_number() || value.is_string() || value.is_boolean();
    return false;
}

const char* type_name(const nlohmann::json& value) {
    return value.is_number_integer() ? "integer" : value.type_name();
}

bool is_json_type(const std::string& name) {
    return name == "number" || name == "integer" || name == "string" || name == "boolean" ||
           name == "array";
}

Json ref(const std::string& shape) {
    return {{"$ref", "#/$defs/" + shape}};
}

Json type_schema(const FieldType& type) {
    Json schema;
    if (type.json_type == "array") {
        schema = {
            {"type", "array"},
            {"items", is_json_type(type.shape) ? Json{{"type", type.shape}} : ref(type.shape)}};
    } else if (type.map) {
        schema = {{"type", "object"}, {"additionalProperties", ref(type.shape)}};
    } else if (!type.shape.empty()) {
        schema = ref(type.shape);
    } else if (type.json_type == "scalar") {
        schema = {{"type", Json::array({"number", "string", "boolean"})}};
    } else {
        schema = {{"type", type.json_type}};
    }
    if (type.nullable) schema = {{"anyOf", Json::array({schema, {{"type", "null"}}})}};
    return schema;
}

}  // namespace

FieldType number(bool nullable) {
    return {"number", "", nullable, false};
}
FieldType integer(bool nullable) {
    return {"integer", "", nullable, false};
}
FieldType text(bool nullable) {
    return {"string", "", nullable, false};
}
FieldType boolean() {
    return {"boolean", "", false, false};
}
FieldType scalar() {
    return {"scalar", "", false, false};
}
FieldType shape(const std::string& name, bool nullable) {
    return {"object", name, nullable, false};
}
FieldType array_of(const std::string& item) {
    return {"array", item, false, false};
}
FieldType map_of(const std::string& shape_name) {
    return {"object", shape_name, false, true};
}

void deprecate(std::vector<Field>& fields, const std::string& name,
               const std::string& replacement) {
    const auto named = [&fields](const std::string& n) {
        return std::find_if(fields.begin(), fields.end(),
                            [&n](const Field& f) { return f.name == n; });
    };
    const auto field = named(name);
    if (field == fields.end() || named(replacement) == fields.end())
        throw std::logic_error("schema: cannot deprecate '" + name + "' for '" + replacement + "'");
    field->deprecated = replacement;
}

void Registry::add(Shape shape) {
    for (const Shape& existing : m_shapes)
        if (existing.name == shape.name)
            throw std::logic_error("schema: shape '" + shape.name + "' registered twice");
    m_shapes.push_back(std::move(shape));
}

const Shape& Registry::at(const std::string& name) const {
    for (const Shape& shape : m_shapes)
        if (shape.name == name) return shape;
    throw std::logic_error("schema: no shape '" + name + "'");
}

Json Registry::json_schema(
    const std::vector<std::pair<std::string, std::string>>& documents) const {
    Json defs = Json::object();
    for (const Shape& shape : m_shapes) {
        Json properties = Json::object();
        Json required = Json::array();
        for (const Field& field : shape.fields) {
            Json property = type_schema(field.type);
            property["description"] = field.doc;
            if (!field.deprecated.empty()) {
                property["description"] =
                    field.doc + " (deprecated: read " + field.deprecated + ")";
                property["deprecated"] = true;
            }
            property["unit"] = field.unit;
            properties[field.name] = property;
            if (field.required) required.push_back(field.name);
        }
        defs[shape.name] = {{"type", "object"},
                            {"description", shape.doc},
                            {"properties", properties},
                            {"required", required},
                            {"additionalProperties", false}};
    }
    Json files = Json::object();
    for (const auto& [file, shape] : documents) files[file] = ref(shape);
    return {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
            {"title", "bvhsim output files"},
            {"documents", files},
            {"$defs", defs}};
}

void Registry::check_field(const nlohmann::json& value, const FieldType& type,
                           const std::string& path, std::vector<std::string>& out) const {
    if (value.is_null()) {
        if (!type.nullable) out.push_back(path + ": null where a value is required");
        return;
    }
    if (!has_type(value, type.json_type)) {
        out.push_back(path + ": expected " + type.json_type + ", got " + type_name(value));
        return;
    }
    auto check_item = [&](const nlohmann::json& item, const std::string& item_path) {
        if (is_json_type(type.shape)) {
            if (!has_type(item, type.shape))
                out.push_back(item_path + ": expected " + type.shape + ", got " + type_name(item));
            return;
        }
        for (const std::string& v : violations(item, type.shape))
            out.push_back(item_path + "." + v);
    };
    if (type.shape.empty()) return;
    if (type.json_type == "array") {
        for (size_t i = 0; i < value.size(); ++i)
            check_item(value[i], path + "[" + std::to_string(i) + "]");
    } else if (type.map) {
        for (const auto& [key, item] : value.items()) check_item(item, path + "." + key);
    } else {
        check_item(value, path);
    }
}

std::vector<std::string> Registry::violations(const nlohmann::json& value,
                                              const std::string& shape_name) const {
    std::vector<std::string> out;
    const Shape& shape = at(shape_name);
    if (!value.is_object()) return {"(" + shape_name + "): expected an object"};
    for (const auto& entry : value.items()) {
        const std::string& key = entry.key();
        const nlohmann::json& item = entry.value();
        const auto field = std::find_if(shape.fields.begin(), shape.fields.end(),
                                        [&key](const Field& f) { return f.name == key; });
        if (field == shape.fields.end()) {
            out.push_back(key + ": not a field of " + shape_name);
            continue;
        }
        check_field(item, field->type, key, out);
    }
    for (const Field& field : shape.fields)
        if (field.required && !value.contains(field.name))
            out.push_back(field.name + ": missing from " + shape_name);
    return out;
}

}  // namespace bvhsim::stats
