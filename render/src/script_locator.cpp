#include "bvhsim/render/script_locator.h"

#include <cstdlib>
#include <system_error>

namespace bvhsim::render {

std::optional<std::filesystem::path> find_script(const std::string& name,
                                                 const char* override_variable) {
    if (const char* path = std::getenv(override_variable); path && *path) return path;
    std::error_code error;
    // Linux: the running executable, whatever the working directory or argv[0].
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error) return std::nullopt;
    const std::filesystem::path relative = std::filesystem::path("share/bvhsim/scripts") / name;
    for (std::filesystem::path dir = exe.parent_path(); !dir.empty(); dir = dir.parent_path()) {
        const std::filesystem::path candidate = dir / relative;
        if (std::filesystem::is_regular_file(candidate, error)) return candidate;
        if (dir == dir.parent_path()) break;  // the root
    }
    return std::nullopt;
}

}  // namespace bvhsim::render
