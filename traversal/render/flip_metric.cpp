#include "render/flip_metric.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

namespace bvhsim::render {
namespace {

// Single-quoted for /bin/sh.
std::string shell_quote(const std::string& text) {
    std::string out = "'";
    for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

FlipResult unavailable(size_t count, std::string why) {
    FlipResult result;
    result.means.assign(count, std::nullopt);
    result.warning = "FLIP not computed: " + why;
    return result;
}

}  // namespace

std::string flip_script_path() {
    if (const char* path = std::getenv("BVHSIM_FLIP_SCRIPT"); path && *path) return path;
    return std::string(BVHSIM_SOURCE_DIR) + "/scripts/flip_mean.py";
}

FlipResult flip_means(const std::string& reference_png, const std::vector<std::string>& test_pngs,
                      const std::string& map_dir, bool hdr) {
    const std::string script = flip_script_path();
    if (!std::filesystem::exists(script)) return unavailable(test_pngs.size(), script + " missing");
    std::string command = "python3 " + shell_quote(script) + " " + shell_quote(reference_png);
    for (const auto& test : test_pngs) command += " " + shell_quote(test);
    if (!map_dir.empty()) command += " --map-dir " + shell_quote(map_dir);
    if (hdr) command += " --hdr";
    command += " 2>/dev/null";
    std::FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return unavailable(test_pngs.size(), "cannot start python3");
    std::string output;
    char buffer[4096];
    for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
    const int status = pclose(pipe);
    const auto answer = nlohmann::json::parse(output, nullptr, false);
    if (answer.is_discarded() || !answer.is_object())
        return unavailable(test_pngs.size(), "python3 or flip-evaluator missing (exit status " +
                                                 std::to_string(status) + ")");
    if (answer.contains("error"))
        return unavailable(test_pngs.size(), answer["error"].get<std::string>());
    FlipResult result;
    const auto& means = answer["flip_mean"];
    for (size_t i = 0; i < test_pngs.size(); ++i) {
        if (means.is_array() && i < means.size() && means[i].is_number())
            result.means.push_back(means[i].get<double>());
        else
            result.means.push_back(std::nullopt);
    }
    return result;
}

}  // namespace bvhsim::render
