#include "bvhsim/visits/visits_schema.h"

#include <string>
#include <vector>

namespace bvhsim::visits {
namespace {

using stats::array_of;
using stats::Field;
using stats::integer;
using stats::map_of;
using stats::number;
using stats::shape;
using stats::text;

using Fields = std::vector<Field>;

// An instruction count under its name and under the deprecated "fetches" name it had first
// (each instruction fetches one node: docs/visits.md).
void add_count(Fields& fields, const std::string& old_name, const std::string& name,
               const stats::FieldType& type, const std::string& unit, const std::string& doc,
               bool required = true) {
    fields.push_back({old_name, type, unit, doc, required});
    fields.push_back({name, type, unit, doc, required});
    stats::deprecate(fields, old_name, name);
}

// The box and triangle instruction counts of a section.
void add_instruction_counts(Fields& fields) {
    add_count(fields, "box_fetches", "box_instructions", integer(), "instructions",
              "box node instructions");
    add_count(fields, "tri_fetches", "tri_instructions", integer(), "instructions",
              "triangle node instructions");
}

// exact minus LOD, in the LOD run of a comparison only.
void add_savings(Fields& fields) {
    add_count(fields, "box_fetches_saved", "box_instructions_saved", integer(), "instructions",
              "box instructions the extension saved (exact minus LOD)", false);
    add_count(fields, "tri_fetches_saved", "tri_instructions_saved", integer(), "instructions",
              "triangle instructions the extension saved (exact minus LOD)", false);
}

void add_distributions(stats::Registry& registry) {
    Fields per_ray = {{"count", integer(), "rays", ""}};
    for (const char* name : {"mean", "p50", "p90", "p99", "max"})
        per_ray.push_back({name, number(true), "instructions", "null without rays"});
    registry.add({"VisitsPerRay", "instructions per ray: mean and percentiles", per_ray});
    Fields distribution = {{"count", integer(), "", "values"}};
    for (const char* name : {"mean", "min", "p10", "p50", "p90", "p99", "max"})
        distribution.push_back({name, number(true), "", "null without values"});
    registry.add({"VisitsDistribution", "a distribution's mean and percentiles", distribution});
    registry.add({"VisitsHistogram",
                  "size-test ratios of the examined children, 8 log bins per decade",
                  {{"edges", array_of("number"), "", "bin edges, 0.01 to 1e4"},
                   {"counts", array_of("integer"), "children", "per bin"}}});
}

void add_ray_shapes(stats::Registry& registry) {
    registry.add(
        {"VisitsChangedOutcome",
         "rays whose outcome the extension changed",
         {{"count", integer(), "rays", ""},
          {"miss_to_hit", integer(), "rays", ""},
          {"hit_to_miss", integer(), "rays", ""},
          {"fraction", number(), "", "count / paired rays"},
          {"unpaired", integer(), "rays", "rays without a partner query in the other run"}}});
    Fields rays = {
        {"count", integer(), "rays", ""},
        {"miss_fraction", number(), "", "rays that end on nothing"},
        {"changed_outcome", shape("VisitsChangedOutcome", true), "", "null with one run"}};
    add_count(rays, "miss_fetch_share", "miss_instruction_share", number(), "",
              "share of the instructions on rays that end on nothing");
    add_count(rays, "fetches_per_ray", "instructions_per_ray", shape("VisitsPerRay"), "", "");
    Fields by_type = rays;
    registry.add({"VisitsRayTypeRays", "one ray type's rays", by_type});
    rays.push_back({"by_ray_type", map_of("VisitsRayTypeRays"), "", "per ray type"});
    registry.add({"VisitsRays", "the rays of a run", rays});
}

void add_section_shapes(stats::Registry& registry) {
    const Fields extension = {
        {"proxies", integer(), "", "children the extension accepted"},
        {"lod_tests", integer(), "", "children the LOD test examined"},
        {"proxy_passes", integer(), "", "children the coverage draw passed by"},
        {"coverage_reads", integer(), "reads", "coverage-table reads"}};
    Fields totals = extension;
    totals.push_back({"rays", integer(), "rays", ""});
    add_instruction_counts(totals);
    add_savings(totals);
    registry.add({"VisitsTotals", "a run's sums (those of by_depth)", totals});
    Fields depth = extension;
    depth.push_back({"depth", integer(), "", "the root is 0"});
    add_instruction_counts(depth);
    add_savings(depth);
    add_count(depth, "origin_inside_fetches", "origin_inside_instructions", integer(),
              "instructions", "box nodes fetched whose box holds the ray origin");
    registry.add({"VisitsDepth", "one depth of the tree", depth});
    Fields outcome = {{"rays", integer(), "rays", ""},
                      {"ray_fraction", number(), "", ""},
                      {"proxies", integer(), "", ""},
                      {"saving_share", number(), "", "share of the saving (LOD run)", false}};
    add_instruction_counts(outcome);
    add_savings(outcome);
    add_count(outcome, "fetch_share", "instruction_share", number(), "", "share of the run's");
    add_count(outcome, "fetch_histogram", "instruction_histogram", array_of("array"), "",
              "[instructions per ray, rays] pairs; not per ray type", false);
    registry.add({"VisitsOutcome", "the rays of one outcome in both runs", outcome});
    Fields outcomes;
    for (const char* name : {"hit_both", "miss_both", "miss_to_hit", "hit_to_miss", "unpaired"})
        outcomes.push_back({name, shape("VisitsOutcome"), "", ""});
    registry.add({"VisitsOutcomes", "the rays by outcome", outcomes});
    Fields bounce = {{"rays", integer(), "rays", ""},
                     {"proxies", integer(), "", ""},
                     {"miss_fraction", number(), "", ""}};
    add_instruction_counts(bounce);
    add_savings(bounce);
    registry.add({"VisitsBounce", "the rays of one bounce (camera rays: 0)", bounce});
    Fields type = bounce;
    add_count(type, "origin_inside_fetches", "origin_inside_instructions", integer(),
              "instructions", "");
    type.push_back({"by_depth", array_of("VisitsDepth"), "", ""});
    type.push_back({"by_outcome", shape("VisitsOutcomes"), "", "without histograms"});
    registry.add({"VisitsRayType", "the rays of one ray type", type});
}

void add_run_shapes(stats::Registry& registry) {
    Fields accepted = {{"count", integer(), "", "every child the extension accepted"},
                       {"candidate_ratio_histogram", shape("VisitsHistogram"), "", ""}};
    for (const char* name : {"depth", "diagonal", "distance", "ratio", "parent_ratio", "triangles"})
        accepted.push_back({name, shape("VisitsDistribution"), "", ""});
    registry.add({"VisitsAccepted", "the accepted children", accepted});
    Fields hot = {{"node", text(), "", "node pointer, hex"},
                  {"kind", text(), "", "box, triangle, ..."},
                  {"depth", integer(), "", ""},
                  {"box_diagonal", number(true), "scene units", ""},
                  {"triangles", integer(), "triangles", "under the node"}};
    add_count(hot, "fetches", "instructions", integer(), "instructions", "");
    add_count(hot, "fetch_share", "instruction_share", number(), "", "");
    registry.add({"VisitsHotNode", "one of the most fetched nodes", hot});
    registry.add({"VisitsRun",
                  "the node visits of one run (exact or LOD)",
                  {{"totals", shape("VisitsTotals"), "", ""},
                   {"rays", shape("VisitsRays"), "", ""},
                   {"by_depth", array_of("VisitsDepth"), "", ""},
                   {"by_outcome", shape("VisitsOutcomes"), "", ""},
                   {"accepted", shape("VisitsAccepted"), "", ""},
                   {"hot_nodes", array_of("VisitsHotNode"), "", "the N most fetched"},
                   {"by_ray_type", map_of("VisitsRayType"), "", ""},
                   {"by_bounce", map_of("VisitsBounce"), "", ""},
                   {"lod_policy", text(), "", "the LOD run's policy", false}}});
}

void add_report_shapes(stats::Registry& registry) {
    registry.add({"VisitsRender",
                  "the render a run analysed (--mode)",
                  {{"mode", text(), "", "ao or pt"},
                   {"spp", integer(), "samples/pixel", ""},
                   {"max_bounces", integer(), "", "", false}}});
    Fields source = {{"kind", text(), "", "what was run or read: workload, render or trace"},
                     {"workload", shape("TimingWorkload"), "", "a live run's rays", false},
                     {"render", shape("VisitsRender"), "", "with --mode", false},
                     {"trace", text(), "", "the trace read", false},
                     {"settings", {"object"}, "", "the trace's recorded settings", false},
                     {"baseline_trace", text(), "", "the exact trace", false},
                     {"exact_trace", text(), "", "the exact trace", false}};
    stats::deprecate(source, "baseline_trace", "exact_trace");
    registry.add({"VisitsSource", "what the report was made from", source});
    registry.add({"VisitsReport",
                  "bvhsim visits: where the node instructions go (docs/visits.md)",
                  {{"source", shape("VisitsSource"), "", ""},
                   {"compared", stats::boolean(), "", "both runs present"},
                   {"exact", shape("VisitsRun"), "", "", false},
                   {"lod", shape("VisitsRun"), "", "", false},
                   {"why", text(), "", "the one-line explanation"}}});
}

void add_why_shapes(stats::Registry& registry) {
    registry.add(
        {"VisitsReason",
         "one reason the saving is what it is",
         {{"reason", text(), "", ""}, {"share", number(), "", ""}, {"text", text(), "", ""}}});
    Fields facts = {{"saving_fraction", number(), "", ""},
                    {"main_ray_type", text(), "", "the ray type the extension acts on most"},
                    {"main_ray_type_saving_fraction", number(), "", ""},
                    {"main_ray_type_miss_fraction", number(), "", ""},
                    {"origin_inside_box_share", number(), "", ""},
                    {"shallow_depths", integer(), "", "depths above the accepted proxies"},
                    {"shallow_box_share", number(), "", ""},
                    {"miss_to_hit_saving_share", number(), "", ""},
                    {"miss_to_hit_ray_fraction", number(), "", ""},
                    {"hit_both_saving_share", number(), "", ""},
                    {"unpaired_saving_share", number(), "", ""},
                    {"unpaired_ray_fraction", number(), "", ""},
                    {"top_bounce", text(true), "", "null without bounces"},
                    {"top_bounce_saving_share", number(), "", ""}};
    add_count(facts, "main_ray_type_miss_fetch_share", "main_ray_type_miss_instruction_share",
              number(), "", "");
    add_count(facts, "miss_both_fetch_share", "miss_both_instruction_share", number(), "", "");
    registry.add({"VisitsWhyFacts", "every number the why sentence uses", facts});
    registry.add({"VisitsWhy",
                  "why.json of bvhsim visits --out",
                  {{"label", text(), "", ""},
                   {"why", text(), "", "the sentence"},
                   {"facts", shape("VisitsWhyFacts"), "", ""},
                   {"reasons", array_of("VisitsReason"), "", "the three largest, by share"}}});
}

}  // namespace

void add_visits_shapes(stats::Registry& registry) {
    add_distributions(registry);
    add_ray_shapes(registry);
    add_section_shapes(registry);
    add_run_shapes(registry);
    add_report_shapes(registry);
    add_why_shapes(registry);
}

}  // namespace bvhsim::visits
