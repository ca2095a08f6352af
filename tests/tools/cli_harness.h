// cli_harness.h: runs the bvhsim binary for the end-to-end tests of tests/tools/ (one harness
// for every suite there): its exit status, stdout and stderr, in a scratch folder of the build.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace bvhsim::test {

namespace fs = std::filesystem;

struct CommandRun {
    bool exited = false;  ///< false: killed by a signal
    int status = -1;      ///< the exit status (timeout(1) gives 124 for a hang)
    std::string out, err;
};

/// A file's bytes ("" when it is missing).
inline std::string slurp(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

/// test_tmp/<suite>/<name> of the build folder, created (and emptied first when `fresh`).
inline fs::path scratch(const std::string& suite, const std::string& name = "", bool fresh = true) {
    const fs::path dir = fs::path(BVHSIM_BINARY_DIR) / "test_tmp" / suite / name;
    if (fresh && !name.empty()) fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

struct RunOptions {
    /// Where stdout.txt and stderr.txt go; empty: files of this process under test_tmp/runs
    /// (ctest runs a suite's cases in parallel processes).
    fs::path dir;
    std::string env;    ///< variable assignments for the command, e.g. "A=1 B=2"
    std::string input;  ///< fed on stdin (otherwise /dev/null)
    int timeout_s = 0;  ///< > 0: timeout(1) turns a hang into status 124
};

/// Runs `bvhsim args` (BVHSIM_EXE) and collects its status and output.
inline CommandRun run_bvhsim(const std::string& args, const RunOptions& options = {}) {
    static std::atomic<int> counter{0};
    const std::string id = std::to_string(getpid()) + "." + std::to_string(counter++);
    const fs::path dir = options.dir.empty() ? scratch("runs", "", false) : options.dir;
    const fs::path out = options.dir.empty() ? dir / ("stdout." + id) : dir / "stdout.txt";
    const fs::path err = options.dir.empty() ? dir / ("stderr." + id) : dir / "stderr.txt";
    std::string in = "/dev/null";
    if (!options.input.empty()) {
        in = (scratch("runs", "", false) / ("stdin." + id)).string();
        std::ofstream(in) << options.input;
    }
    const std::string timeout =
        options.timeout_s > 0 ? "timeout " + std::to_string(options.timeout_s) + " " : "";
    const std::string command = options.env + " " + timeout + std::string(BVHSIM_EXE) + " " + args +
                                " < " + in + " > " + out.string() + " 2> " + err.string();
    const int raw = std::system(command.c_str());
    CommandRun run;
    run.exited = WIFEXITED(raw);
    run.status = run.exited ? WEXITSTATUS(raw) : -1;
    run.out = slurp(out);
    run.err = slurp(err);
    if (options.dir.empty()) {
        fs::remove(out);
        fs::remove(err);
    }
    return run;
}

}  // namespace bvhsim::test
