#include "output_schema.h"

#include <filesystem>

#include "bvhsim/render/render_schema.h"
#include "bvhsim/study/sweep_schema.h"
#include "bvhsim/timing/timing_schema.h"
#include "bvhsim/visits/visits_schema.h"

namespace bvhsim::cli {
namespace {

using stats::Field;
using stats::integer;
using stats::number;
using stats::shape;
using stats::text;

void add_timing_command_shapes(stats::Registry& registry) {
    registry.add(
        {"TimingWorkload",
         "the rays bvhsim timing traced (a workload, not a trace)",
         {{"scene", text(), "", ""},
          {"rays", text(), "", "\"ao\" or \"camera\""},
          {"width", integer(), "pixels", ""},
          {"height", integer(), "pixels", ""},
          {"angle_degrees", number(), "degrees", "the LOD cone half-angle T"},
          render::lod_policy_field(),
          {"ao_rays", integer(), "rays/pixel", ""},
          {"backend", text(), "", ""},
          {"seed", integer(), "", ""},
          {"ao_length", number(true), "scene units", "null: 0.1 x the scene diagonal"},
          {"bvh_format", text(), "", "node formats: \"radv\", \"amdvlk\" or their settings"}}});
    registry.add({"ModelCost",
                  "what the timing model itself cost (not reproducible)",
                  {{"seconds", number(), "s", "wall time in the model"},
                   {"lane_instructions", integer(), "instructions", "lane instructions simulated"},
                   {"lane_instructions_per_second", number(), "instructions/s", ""}}});
    // bvhsim timing --json: the (LOD) frame's report, and beside it what the run compared.
    stats::Shape command = registry.at("TimingReport");
    command.name = "TimingCommandReport";
    command.doc = "bvhsim timing --json: the frame's TimingReport, the exact frame's when compared";
    command.fields.push_back({"baseline", shape("TimingReport"), "", "exact frame", false});
    command.fields.push_back({"exact", shape("TimingReport"), "", "exact frame", false});
    stats::deprecate(command.fields, "baseline", "exact");
    command.fields.push_back({"relative", shape("TimingRelative"), "", "LOD / exact", false});
    command.fields.push_back(
        {"sensitivity", shape("SensitivityBand"), "", "with --sensitivity", false});
    command.fields.push_back({"workload", shape("TimingWorkload"), "", "without --trace", false});
    command.fields.push_back({"view", shape("View"), "", "without --trace", false});
    command.fields.push_back(
        {"density", shape("TimingDensity"), "", "without --trace: the rays timed", false});
    command.fields.push_back({"model", shape("ModelCost"), "", "the model's own cost"});
    registry.add(command);
}

stats::Registry build_registry() {
    stats::Registry registry;
    timing::add_timing_shapes(registry);
    render::add_render_shapes(registry);
    add_timing_command_shapes(registry);
    visits::add_visits_shapes(registry);
    study::add_sweep_shapes(registry);
    return registry;
}

}  // namespace

const stats::Registry& output_registry() {
    static const stats::Registry registry = build_registry();
    return registry;
}

const std::vector<std::pair<std::string, std::string>>& output_documents() {
    static const std::vector<std::pair<std::string, std::string>> documents = {
        {"stats.json", "RenderStats"},
        {"timing.json", "TimingCommandReport"},
        {"table.json", "SweepTable"},
        {"visits.json", "VisitsReport"},
        {"why.json", "VisitsWhy"}};
    return documents;
}

std::string document_shape(const std::string& path) {
    const std::string name = std::filesystem::path(path).filename().string();
    for (const auto& [file, shape_name] : output_documents())
        if (file == name) return shape_name;
    return "";
}

}  // namespace bvhsim::cli
