// visits_schema.h: the shapes of `bvhsim visits`' visits.json and why.json (docs/visits.md
// lists the keys), registered once like the other outputs' (stats/schema.h), so that
// `bvhsim schema --check` and the JSON Schema cover them and their deprecated keys.
#pragma once

#include "bvhsim/stats/schema.h"

namespace bvhsim::visits {

/// Registers VisitsReport (visits.json, and `bvhsim visits --json`), VisitsWhy (why.json) and
/// the shapes they are made of. Needs the TimingWorkload shape (the workload a live run traced)
/// registered first.
void add_visits_shapes(stats::Registry& registry);

}  // namespace bvhsim::visits
