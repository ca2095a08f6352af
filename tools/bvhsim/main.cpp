// bvhsim: a cycle-approximate simulator of image_bvh_intersect_ray and its LOD extension.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "bvhsim/stats/output_file.h"
#include "commands.h"

namespace bvhsim::cli {

std::span<const Command> commands() {
    static const Command table[] = {
        {"isa", "evaluate instructions given as JSON lines", run_isa},
        {"scenes", "list the built-in scenes with their triangle counts", run_scenes},
        {"bvh", "build a scene's BVH and print its statistics", run_bvh},
        {"traverse", "trace camera or AO rays: node fetches per ray and speed", run_traverse},
        {"render", "render exact, LOD and noise-floor images (ao or pt): images and stats",
         run_render},
        {"sweep", "run a grid of scenes x modes x angles x AO lengths into one table", run_sweep},
        {"trace", "record, inspect and replay instruction traces", run_trace},
        {"timing", "run the cycle-approximate timing model on a trace or a workload", run_timing},
        {"visits", "node-visit statistics: where fetches go and where LOD saves them", run_visits},
        {"schema", "write the output files' JSON Schema, or check a file against it", run_schema},
    };
    return table;
}

}  // namespace bvhsim::cli

namespace {

void print_usage(std::FILE* out) {
    std::fprintf(out,
                 "usage: bvhsim <command> [options]   (bvhsim <command> --help)\n\ncommands:\n");
    for (const auto& command : bvhsim::cli::commands())
        std::fprintf(out, "  %-8.*s %.*s\n", static_cast<int>(command.name.size()),
                     command.name.data(), static_cast<int>(command.summary.size()),
                     command.summary.data());
}

// A standard stream the caller closed (`>&-`) is opened on /dev/null read-only: writes to it
// then fail (and are reported) instead of the descriptor being reused by the first file the
// command opens, which would then receive the command's standard output.
void fill_closed_standard_streams() {
    for (int fd = 0; fd <= 2; ++fd)
        if (::fcntl(fd, F_GETFD) < 0 && errno == EBADF) {
            const int opened = ::open("/dev/null", O_RDONLY);
            if (opened >= 0 && opened != fd) {
                ::dup2(opened, fd);
                ::close(opened);
            }
        }
}

// The command's exit status, or 2 when its standard output was not written whole.
int with_stdout_checked(int status, const char* command) {
    try {
        bvhsim::output::check_stdout();
    } catch (const std::exception& error) {
        std::fprintf(stderr, "bvhsim %s: %s\n", command, error.what());
        return 2;
    }
    return status;
}

}  // namespace

int main(int argc, char** argv) {
    fill_closed_standard_streams();
    std::vector<std::string_view> args(argv + 1, argv + argc);
    if (args.empty()) {
        print_usage(stderr);
        return 2;
    }
    if (args[0] == "--help" || args[0] == "-h") {
        print_usage(stdout);
        return with_stdout_checked(0, "--help");
    }
    for (const auto& command : bvhsim::cli::commands()) {
        if (command.name != args[0]) continue;
        bvhsim::output::install_interrupt_cleanup("bvhsim " + std::string(command.name));
        try {
            return with_stdout_checked(command.run(bvhsim::cli::Args(args).subspan(1)), argv[1]);
        } catch (const std::exception& error) {
            std::fprintf(stderr, "bvhsim %s: %s\n", argv[1], error.what());
            return 2;
        }
    }
    std::fprintf(stderr, "bvhsim: unknown command '%s' (bvhsim --help lists them)\n", argv[1]);
    return 2;
}
