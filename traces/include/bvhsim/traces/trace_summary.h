// trace_summary.h: what `bvhsim trace info` reports of a trace: its header (version,
// fingerprint, T#, model options, stack limit), its totals and bytes, its rays and fetches by
// ray type and bounce, and the settings it was recorded with (FORMAT.md).
#pragma once

#include <nlohmann/json.hpp>

#include "bvhsim/traces/trace_reader.h"

namespace bvhsim::traces {

/// Reads every block of `reader` (from where it stands) and summarises the trace.
nlohmann::ordered_json trace_summary(TraceReader& reader);

}  // namespace bvhsim::traces
