// schema.h: the output files' fields, each registered once with its unit and doc string
// (docs/conventions.md §4). A component describes the objects it writes (a render's cost, the
// timing report, a sweep row) as Shapes; `bvhsim schema` gathers them into one JSON Schema
// file (docs/schema.json) that the Python scripts validate the outputs against, and the
// tests check every written file against the same shapes.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace bvhsim::stats {

/// What a field holds: a JSON type, or another registered shape by name.
struct FieldType {
    std::string json_type;  ///< "number", "integer", "string", "boolean", "array", "object"
    std::string shape;      ///< when set: the field is this shape (an object), the shape or
                            ///< JSON type of each item ("array"), or of each value (a map)
    bool nullable = false;  ///< may be null (a quantity that was not measured)
    bool map = false;       ///< an object whose keys are data, each value `shape`
};

FieldType number(bool nullable = false);
FieldType integer(bool nullable = false);
FieldType text(bool nullable = false);
FieldType boolean();
/// A number, a string or a boolean (a parameter value of any type).
FieldType scalar();
FieldType shape(const std::string& name, bool nullable = false);
FieldType array_of(const std::string& item_json_type_or_shape);
/// An object whose keys are data (a ray type, a bounce), each value `shape`.
FieldType map_of(const std::string& shape);

struct Field {
    std::string name;
    FieldType type;
    std::string unit;  ///< "" for a count of things named by the field, a name or a flag
    std::string doc;
    bool required = true;  ///< present in every file of its kind
    /// Set: the field is kept for older readers and `deprecated` names the one to read instead
    /// (keys are extended, never renamed: docs/conventions.md §4).
    std::string deprecated = {};
};

/// Marks the field `name` of `fields` deprecated in favour of `replacement`; throws
/// std::logic_error when either is not among them.
void deprecate(std::vector<Field>& fields, const std::string& name, const std::string& replacement);

/// A JSON object with a fixed set of fields.
struct Shape {
    std::string name;
    std::string doc;
    std::vector<Field> fields;
};

/// A collection of shapes, each registered once; adding a second shape of the same name
/// throws std::logic_error.
class Registry {
  public:
    void add(Shape shape);
    const Shape& at(const std::string& name) const;
    const std::vector<Shape>& shapes() const { return m_shapes; }

    /// JSON Schema (draft 2020-12): one $defs entry per shape, "unit" beside each
    /// "description", no additional properties; `documents` maps a file name to its shape.
    nlohmann::ordered_json json_schema(
        const std::vector<std::pair<std::string, std::string>>& documents) const;

    /// The paths in `value` that break `shape`: unknown or missing fields, wrong types
    /// ("exact.by_ray_type.ao.cycles: expected integer, got string"). Empty when it conforms.
    std::vector<std::string> violations(const nlohmann::json& value,
                                        const std::string& shape) const;

  private:
    void check_field(const nlohmann::json& value, const FieldType& type, const std::string& path,
                     std::vector<std::string>& out) const;
    std::vector<Shape> m_shapes;
};

}  // namespace bvhsim::stats
