// script_locator.h: finds the Python helpers bvhsim runs (FLIP, plots) next to the running
// executable, so that a moved or installed binary keeps them and no source path is compiled in.
// The build copies scripts/<name> to <build>/share/bvhsim/scripts/<name>; an install puts them
// in <prefix>/share/bvhsim/scripts/. The executable's folder and its ancestors are searched for
// that relative path, nearest first.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace bvhsim::render {

/// The path of helper script `name` (e.g. "flip_mean.py"): the environment variable
/// `override_variable` when it is set and not empty, else the first
/// `<dir>/share/bvhsim/scripts/<name>` that exists for dir = the running executable's folder and
/// its ancestors; nullopt when none exists.
std::optional<std::filesystem::path> find_script(const std::string& name,
                                                 const char* override_variable);

}  // namespace bvhsim::render
