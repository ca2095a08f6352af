// render_fields.h: the fields of a render's costs and of a comparison's LOD / exact ratios, each
// declared once: its name, type, unit and meaning, and how it is read from the typed result
// (RayCost, the two RenderResults). stats.json's cost and `relative` objects are written from
// these tables, the RayCost and RelativeCost shapes (docs/schema.json) are their fields, and the
// `bvhsim render` summary reads its costs through them, so none can drift from the others
// (docs/conventions.md §4).
#pragma once

#include <functional>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "bvhsim/render/ray_stats.h"
#include "bvhsim/render/renderers.h"
#include "bvhsim/stats/schema.h"

namespace bvhsim::render {

/// One output field and its reader.
template <typename Source>
struct ResultField {
    stats::Field field;
    std::function<nlohmann::ordered_json(const Source&)> read;
};

/// A set of rays' costs: stats.json's exact, lod, noise_floor_render and by_ray_type entries.
using CostField = ResultField<RayCost>;

/// A comparison's exact and LOD renders: stats.json's `relative`.
struct RenderPair {
    const RenderResult& exact;
    const RenderResult& lod;
};
using RelativeField = ResultField<RenderPair>;

/// The fields in the order stats.json writes them (the order never changes; new fields are
/// appended, old names kept and marked deprecated).
const std::vector<CostField>& cost_fields();
const std::vector<RelativeField>& relative_fields();

/// The declared field `name`; std::logic_error when there is none (a reader of a field that
/// was never written fails on its first use, in the tests).
const CostField& cost_field(std::string_view name);
const RelativeField& relative_field(std::string_view name);

/// Every field of `table`, in order, read from `source`.
template <typename Source>
nlohmann::ordered_json fields_json(const std::vector<ResultField<Source>>& table,
                                   const Source& source) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (const ResultField<Source>& entry : table) out[entry.field.name] = entry.read(source);
    return out;
}

/// The fields of `table` (the schema's shape).
template <typename Source>
std::vector<stats::Field> fields_of(const std::vector<ResultField<Source>>& table) {
    std::vector<stats::Field> out;
    for (const ResultField<Source>& entry : table) out.push_back(entry.field);
    return out;
}

}  // namespace bvhsim::render
