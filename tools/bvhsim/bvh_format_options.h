// bvh_format_options.h: the node-format options (bvhsim/bvh/node_format.h), shared by every
// subcommand that builds a BVH (bvh, render, sweep, timing, visits, trace record, traverse):
//   --bvh-format radv|amdvlk         the preset (default radv)
//   --box16 none|leaf|mixed|all      which box nodes are fp16 (overrides the preset's)
//   --box16-threshold X              Mixed's surface-area ratio (default 1.1)
//   --triangle-pairs on|off|rotated  edge-sharing triangles share a node
//   --collapse widest|dense          how box nodes take their children
#pragma once

#include <string>

#include "bvhsim/bvh/node_format.h"
#include "cli_args.h"

namespace bvhsim::cli {

void add_bvh_format_options(OptionParser& options);

/// The format the options ask for; UsageError for a bad value.
bvh::NodeFormat bvh_format_from(const OptionParser& options);

/// A preset or settings name (bvh::format_name), as `--bvh-formats` items give them;
/// UsageError naming `option` for another word.
bvh::NodeFormat parse_bvh_format(const std::string& name, const std::string& option);

}  // namespace bvhsim::cli
