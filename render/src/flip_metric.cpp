#include "bvhsim/render/flip_metric.h"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "bvhsim/render/script_locator.h"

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
    const auto path = find_script("flip_mean.py", "BVHSIM_FLIP_SCRIPT");
    return path ? path->string()
                : std::string(
                      "share/bvhsim/scripts/flip_mean.py beside the executable (or "
                      "BVHSIM_FLIP_SCRIPT)");
}

std::vector<FlipResult> flip_jobs(const std::vector<FlipJob>& jobs) {
    auto all_unavailable = [&](const std::string& why) {
        std::vector<FlipResult> out;
        for (const auto& job : jobs) out.push_back(unavailable(job.tests.size(), why));
        return out;
    };
    const std::string script = flip_script_path();
    if (!std::filesystem::exists(script)) return all_unavailable(script + " missing");
    nlohmann::json request = nlohmann::json::array();
    for (const auto& job : jobs)
        request.push_back({{"reference", job.reference},
                           {"tests", job.tests},
                           {"hdr", job.hdr},
                           {"map_dir", job.map_dir}});
    const std::string command = "python3 " + shell_quote(script) + " --jobs " +
                                shell_quote(request.dump()) + " 2>/dev/null";
    std::FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return all_unavailable("cannot start python3");
    std::string output;
    char buffer[4096];
    for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
    const int status = pclose(pipe);
    const auto answer = nlohmann::json::parse(output, nullptr, false);
    // A Python or package that is not installed leaves FLIP out (a warning); a FLIP that ran
    // and failed (an image it could not read, a map it could not write) fails the command,
    // as the files it was to make are missing.
    const bool no_python = WIFEXITED(status) && WEXITSTATUS(status) == 127;
    if (answer.is_discarded() || !answer.is_object()) {
        if (no_python) return all_unavailable("python3 missing");
        throw std::runtime_error("FLIP failed: " + script + " gave no answer (exit status " +
                                 std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                                 ")");
    }
    if (answer.contains("error") && answer["error"].is_string()) {
        if (answer.value("unavailable", false))
            return all_unavailable(answer["error"].get<std::string>());
        throw std::runtime_error(answer["error"].get<std::string>());
    }
    const nlohmann::json empty = nlohmann::json::array();
    const auto& answers = answer.contains("jobs") ? answer["jobs"] : empty;
    std::vector<FlipResult> results;
    for (size_t j = 0; j < jobs.size(); ++j) {
        FlipResult result;
        const nlohmann::json means = answers.is_array() && j < answers.size() &&
                                             answers[j].is_object() &&
                                             answers[j].contains("flip_mean")
                                         ? answers[j]["flip_mean"]
                                         : empty;
        for (size_t i = 0; i < jobs[j].tests.size(); ++i) {
            if (means.is_array() && i < means.size() && means[i].is_number())
                result.means.push_back(means[i].get<double>());
            else
                result.means.push_back(std::nullopt);
        }
        results.push_back(std::move(result));
    }
    return results;
}

FlipResult flip_means(const std::string& reference_png, const std::vector<std::string>& test_pngs,
                      const std::string& map_dir, bool hdr) {
    return flip_jobs({{reference_png, test_pngs, map_dir, hdr}}).front();
}

}  // namespace bvhsim::render
