// A 1920x1080 AO frame timed (exact and LOD at 30 degrees) as a user times it: the `bvhsim
// timing` command end to end in a child process, from start-up and the scene's BVH build to
// the report, with its wall time and peak memory (the child's maximum resident set size).
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

extern char** environ;

namespace bvhsim::bench {
namespace {

// The bvhsim executable of this build: tools/bvhsim beside the benchmark's folder or above it.
std::filesystem::path bvhsim_executable() {
    std::error_code error;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
    for (auto dir = exe.parent_path(); !error && !dir.empty(); dir = dir.parent_path()) {
        const auto candidate = dir / "tools" / "bvhsim";
        std::error_code missing;
        if (std::filesystem::is_regular_file(candidate, missing)) return candidate;
        if (dir == dir.parent_path()) break;
    }
    throw std::runtime_error("frame timing benchmark: no tools/bvhsim beside the benchmark");
}

struct ChildRun {
    double seconds = 0.0;
    double max_rss_bytes = 0.0;
};

// Runs the command with its output discarded; throws unless it exits with status 0.
ChildRun run_child(const std::vector<std::string>& command) {
    std::vector<char*> argv;
    for (const auto& word : command) argv.push_back(const_cast<char*>(word.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    const auto start = std::chrono::steady_clock::now();
    pid_t pid = 0;
    const int failed = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (failed) throw std::system_error(failed, std::generic_category(), "posix_spawn");
    int status = 0;
    rusage usage{};
    if (wait4(pid, &status, 0, &usage) != pid) throw std::runtime_error("wait4 failed");
    ChildRun run;
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run.max_rss_bytes = 1024.0 * static_cast<double>(usage.ru_maxrss);  // Linux: in KiB
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error("frame timing benchmark: " + command[0] + " failed");
    return run;
}

void frame_timing(benchmark::State& state, std::string scene) {
    const std::vector<std::string> command{bvhsim_executable().string(),
                                           "timing",
                                           "--scene",
                                           scene,
                                           "--size",
                                           "1920x1080",
                                           "--angle",
                                           "30",
                                           "--json"};
    double peak = 0.0;
    for (auto _ : state) {
        try {
            const ChildRun run = run_child(command);
            state.SetIterationTime(run.seconds);
            peak = std::max(peak, run.max_rss_bytes);
        } catch (const std::exception& e) {
            state.SkipWithError(e.what());
            return;
        }
    }
    state.counters["max_rss_bytes"] = peak;
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));  // frames per second
}
BENCHMARK_CAPTURE(frame_timing, loft, std::string("loft"))
    ->Name("TimingFrame/loft/ao_1920x1080_exact_and_lod30")
    ->Unit(benchmark::kSecond)
    ->Iterations(3)
    ->UseManualTime();
BENCHMARK_CAPTURE(frame_timing, courtyard, std::string("courtyard"))
    ->Name("TimingFrame/courtyard/ao_1920x1080_exact_and_lod30")
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseManualTime();

}  // namespace
}  // namespace bvhsim::bench
