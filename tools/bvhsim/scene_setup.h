// The subcommands' scene set-up: bvhsim/bvh/prepared_scene.h under the CLI's names, and the
// number lists of the grid options.
#pragma once

#include <string>

#include <vector>

#include "bvhsim/bvh/prepared_scene.h"
#include "view_options.h"

namespace bvhsim::cli {

using bvh::prepare_scene;
using bvh::PreparedScene;

/// "a,b,c" -> numbers; throws UsageError naming the option.
std::vector<float> parse_number_list(const std::string& text, const std::string& option);

}  // namespace bvhsim::cli
