#include "bvhsim/render/render_fields.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace bvhsim::render {
namespace {

using Json = nlohmann::ordered_json;
using stats::integer;
using stats::number;

// A modeled quantity: null unless the rays ran the timing model.
Json if_timed(const RayCost& cost, uint64_t value) {
    return cost.timed ? Json(value) : Json(nullptr);
}

double ratio(double num, double den) {
    return den > 0.0 ? num / den : 0.0;
}

// LOD / exact of a count or a time of the two renders' totals.
template <typename Value>
std::function<Json(const RenderPair&)> lod_over_exact(Value value) {
    return [value](const RenderPair& pair) {
        return Json(ratio(static_cast<double>(value(pair.lod.cost.total())),
                          static_cast<double>(value(pair.exact.cost.total()))));
    };
}

// LOD / exact of a modeled quantity: null unless both renders ran the timing model.
template <typename Value>
std::function<Json(const RenderPair&)> modeled_lod_over_exact(Value value) {
    return [value](const RenderPair& pair) {
        const RayCost e = pair.exact.cost.total(), l = pair.lod.cost.total();
        if (!l.timed || !e.timed) return Json(nullptr);
        return Json(ratio(static_cast<double>(value(l)), static_cast<double>(value(e))));
    };
}

template <typename Table>
const auto& named(const Table& table, std::string_view name, const char* what) {
    const auto found = std::find_if(table.begin(), table.end(),
                                    [name](const auto& entry) { return entry.field.name == name; });
    if (found == table.end())
        throw std::logic_error(std::string("render: no ") + what + " field " + std::string(name));
    return *found;
}

}  // namespace

// The *_fetches names count instructions and reads: each is kept, deprecated, beside its
// correctly named field, which files written before it lack (not required).
const std::vector<CostField>& cost_fields() {
    static const std::vector<CostField> table = {
        {{"rays", integer(), "rays", "rays traced"}, [](const RayCost& c) { return Json(c.rays); }},
        {{"box_fetches", integer(), "instructions", "box node instructions", true,
          "box_instructions"},
         [](const RayCost& c) { return Json(c.box_fetches); }},
        {{"tri_fetches", integer(), "instructions", "triangle node instructions", true,
          "tri_instructions"},
         [](const RayCost& c) { return Json(c.tri_fetches); }},
        {{"range_fetches", integer(), "reads", "triangle-range reads at proxy hits (shaded rays)",
          true, "range_reads"},
         [](const RayCost& c) { return Json(c.range_fetches); }},
        {{"fetches", integer(), "reads", "box + triangle instructions + range reads", true,
          "node_reads"},
         [](const RayCost& c) { return Json(c.fetches()); }},
        {{"box_instructions", integer(), "instructions", "box node instructions", false},
         [](const RayCost& c) { return Json(c.box_fetches); }},
        {{"tri_instructions", integer(), "instructions", "triangle node instructions", false},
         [](const RayCost& c) { return Json(c.tri_fetches); }},
        {{"range_reads", integer(), "reads", "triangle-range reads at proxy hits (shaded rays)",
          false},
         [](const RayCost& c) { return Json(c.range_fetches); }},
        {{"node_reads", integer(), "reads",
          "reads of node memory by lanes: box + triangle instructions (one node each) + range "
          "reads",
          false},
         [](const RayCost& c) { return Json(c.fetches()); }},
        {{"proxies", integer(), "children", "children the extension accepted as hits"},
         [](const RayCost& c) { return Json(c.proxies); }},
        {{"proxy_passes", integer(), "children",
          "coverage policy: accepted children drawn out and passed by (docs/lod_policies.md "
          "§6); absent in stats written before it",
          false},
         [](const RayCost& c) { return Json(c.proxy_passes); }},
        {{"coverage_reads", integer(), "reads",
          "coverage policy: coverage-table reads, one per box node that drew a child (memory "
          "traffic, in the instruction streams); absent in stats written before it",
          false},
         [](const RayCost& c) { return Json(c.coverage_reads); }},
        {{"stack_overflows", integer(), "entries", "stack entries dropped (a full stack)"},
         [](const RayCost& c) { return Json(c.stack_overflows); }},
        {{"misses", integer(), "rays", "rays with no hit"},
         [](const RayCost& c) { return Json(c.misses); }},
        {{"traversal_seconds", number(), "s", "wall time of the traversal (not reproducible)"},
         [](const RayCost& c) { return Json(c.traversal_seconds); }},
        {{"cycles", integer(true), "cycles", "modeled frame cycles; null without timing"},
         [](const RayCost& c) { return if_timed(c, c.cycles); }},
        {{"wave_cycles", integer(true), "cycles", "summed wave lifetimes; null without timing"},
         [](const RayCost& c) { return if_timed(c, c.wave_cycles); }}};
    return table;
}

const std::vector<RelativeField>& relative_fields() {
    const auto reads = [](const RayCost& c) { return c.fetches(); };
    const auto box = [](const RayCost& c) { return c.box_fetches; };
    const auto tri = [](const RayCost& c) { return c.tri_fetches; };
    static const std::vector<RelativeField> table = {
        {{"fetches", number(), "ratio", "node reads", true, "node_reads"}, lod_over_exact(reads)},
        {{"box_fetches", number(), "ratio", "box node instructions", true, "box_instructions"},
         lod_over_exact(box)},
        {{"tri_fetches", number(), "ratio", "triangle node instructions", true, "tri_instructions"},
         lod_over_exact(tri)},
        {{"traversal_seconds", number(), "ratio", "wall time (not reproducible)"},
         lod_over_exact([](const RayCost& c) { return c.traversal_seconds; })},
        {{"cycles", number(true), "ratio", "modeled; null without timing"},
         modeled_lod_over_exact([](const RayCost& c) { return c.cycles; })},
        {{"wave_cycles", number(true), "ratio", "modeled; null without timing"},
         modeled_lod_over_exact([](const RayCost& c) { return c.wave_cycles; })},
        {{"render_seconds", number(), "ratio", "wall time (not reproducible)"},
         [](const RenderPair& pair) {
             return Json(ratio(pair.lod.render_seconds, pair.exact.render_seconds));
         }},
        {{"node_reads", number(), "ratio", "reads of node memory (RayCost.node_reads)", false},
         lod_over_exact(reads)},
        {{"box_instructions", number(), "ratio", "box node instructions", false},
         lod_over_exact(box)},
        {{"tri_instructions", number(), "ratio", "triangle node instructions", false},
         lod_over_exact(tri)}};
    return table;
}

const CostField& cost_field(std::string_view name) {
    return named(cost_fields(), name, "cost");
}

const RelativeField& relative_field(std::string_view name) {
    return named(relative_fields(), name, "relative");
}

}  // namespace bvhsim::render
