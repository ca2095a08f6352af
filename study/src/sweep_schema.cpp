#include "bvhsim/study/sweep_schema.h"

#include <algorithm>
#include <stdexcept>

#include "sweep_column_readers.h"

namespace bvhsim::study {
namespace {

// Appends the correctly named copy of each renamed column (its reader, type, unit and meaning)
// and marks the old one deprecated. The new names are optional: tables written before them
// lack them.
void append_renamed(std::vector<SweepColumn>& columns) {
    for (const auto& [old_name, new_name] : column_readers::renamed_columns()) {
        const auto old =
            std::find_if(columns.begin(), columns.end(),
                         [&name = old_name](const SweepColumn& c) { return c.field.name == name; });
        if (old == columns.end()) throw std::logic_error("sweep: no column " + old_name);
        old->field.deprecated = new_name;
        SweepColumn renamed = *old;
        renamed.field.name = new_name;
        renamed.field.deprecated.clear();
        renamed.field.required = false;
        renamed.json_after.clear();
        renamed.replaces = old_name;
        columns.push_back(std::move(renamed));
    }
}

}  // namespace

const std::vector<SweepColumn>& sweep_column_table() {
    using namespace column_readers;
    static const std::vector<SweepColumn> table = [] {
        std::vector<SweepColumn> columns;
        for (auto group :
             {setting_columns, cost_columns, error_columns, ao_columns, reference_columns,
              regime_columns, format_columns, memory_columns, coverage_columns})
            for (SweepColumn& column : group()) columns.push_back(std::move(column));
        append_renamed(columns);
        return columns;
    }();
    return table;
}

void add_sweep_shapes(stats::Registry& registry) {
    std::vector<stats::Field> row;
    for (const SweepColumn& column : sweep_column_table()) row.push_back(column.field);
    registry.add({"SweepRow", "one LOD render of a sweep, flattened from its stats.json", row});
    using stats::integer;
    using stats::text;
    registry.add({"SweepTable",
                  "table.json of bvhsim sweep",
                  {{"backend", text(), "", "the traversal backend of every cell"},
                   {"threads", integer(), "", "cpu threads (0: all cores)"},
                   {"base_settings", stats::shape("RenderSettings"), "", "what every cell shares"},
                   {"columns", stats::array_of("string"), "", "the SweepRow fields in order"},
                   {"rows", stats::array_of("SweepRow"), "", "one per cell, in grid order"}}});
}

const std::vector<std::string>& sweep_columns() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        for (const SweepColumn& column : sweep_column_table()) out.push_back(column.field.name);
        return out;
    }();
    return names;
}

}  // namespace bvhsim::study
