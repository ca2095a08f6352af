// A 1920x1080 AO frame timed (exact and LOD at 30 degrees) as a user times it: the `bvhsim
// timing` command end to end in a child process, from start-up and the scene's BVH build to
// the report, with its wall time and peak memory (the child's maximum resident set size).
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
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
    int status = 0;
};

// Starts the commands from a process forked when this binary is loaded, before any benchmark
// builds its scenes. A child's peak resident set (ru_maxrss) includes that of the process it
// was spawned from (Linux carries the spawning image's high-water mark across exec), so a
// child of the benchmark process itself, which by then holds the city's BVH, would report
// gigabytes.
class Spawner {
  public:
    Spawner() {
        int requests[2], replies[2];
        if (pipe(requests) != 0 || pipe(replies) != 0) return;
        m_pid = fork();
        if (m_pid == 0) {
            close(requests[1]);
            close(replies[0]);
            serve(requests[0], replies[1]);
        }
        close(requests[0]);
        close(replies[1]);
        m_requests = requests[1];
        m_replies = replies[0];
    }
    ~Spawner() {
        if (m_pid <= 0) return;
        close(m_requests);  // the server's read ends: it exits
        close(m_replies);
        waitpid(m_pid, nullptr, 0);
    }
    Spawner(const Spawner&) = delete;
    Spawner& operator=(const Spawner&) = delete;

    // Runs the command with its output discarded; throws unless it exits with status 0.
    ChildRun run(const std::vector<std::string>& command) const {
        if (m_pid <= 0) throw std::runtime_error("frame timing benchmark: no spawner process");
        std::string request;
        for (const auto& word : command) request += word + '\0';
        const uint64_t size = request.size();
        ChildRun run;
        if (!write_all(m_requests, &size, sizeof size) ||
            !write_all(m_requests, request.data(), request.size()) ||
            !read_all(m_replies, &run, sizeof run))
            throw std::runtime_error("frame timing benchmark: the spawner process failed");
        if (!WIFEXITED(run.status) || WEXITSTATUS(run.status) != 0)
            throw std::runtime_error("frame timing benchmark: " + command[0] + " failed");
        return run;
    }

  private:
    static bool write_all(int fd, const void* data, size_t size) {
        for (auto* p = static_cast<const char*>(data); size > 0;) {
            const ssize_t n = write(fd, p, size);
            if (n <= 0) return false;
            p += n;
            size -= static_cast<size_t>(n);
        }
        return true;
    }
    static bool read_all(int fd, void* data, size_t size) {
        for (auto* p = static_cast<char*>(data); size > 0;) {
            const ssize_t n = read(fd, p, size);
            if (n <= 0) return false;
            p += n;
            size -= static_cast<size_t>(n);
        }
        return true;
    }

    // The forked process: one command per request, until the benchmark closes the pipe.
    [[noreturn]] static void serve(int requests, int replies) {
        for (uint64_t size = 0; read_all(requests, &size, sizeof size);) {
            std::vector<char> words(size);
            if (!read_all(requests, words.data(), size)) break;
            std::vector<char*> argv;
            for (size_t i = 0; i < size; i += std::strlen(&words[i]) + 1) argv.push_back(&words[i]);
            argv.push_back(nullptr);
            ChildRun run;
            run.status = -1;
            posix_spawn_file_actions_t actions;
            posix_spawn_file_actions_init(&actions);
            posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
            const auto start = std::chrono::steady_clock::now();
            pid_t pid = 0;
            rusage usage{};
            if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) == 0 &&
                wait4(pid, &run.status, 0, &usage) == pid) {
                run.seconds =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                run.max_rss_bytes = 1024.0 * static_cast<double>(usage.ru_maxrss);  // in KiB
            }
            posix_spawn_file_actions_destroy(&actions);
            if (!write_all(replies, &run, sizeof run)) break;
        }
        _exit(0);
    }

    pid_t m_pid = -1;
    int m_requests = -1;
    int m_replies = -1;
};

const Spawner kSpawner;  // forked at load time, while this process is small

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
            const ChildRun run = kSpawner.run(command);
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
