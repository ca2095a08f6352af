// why_line.h: the one-line explanation of a visits report ("why the extension saves what it
// saves"), computed from the report's numbers only, with the numbers it used and the reasons
// ranked by size, for the study report to show beside each run.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace bvhsim::visits {

/// {why, facts, reasons}; `label` names the run (scene, mode, angle) at the sentence's start.
nlohmann::ordered_json why_json(const nlohmann::ordered_json& report, const std::string& label);

}  // namespace bvhsim::visits
