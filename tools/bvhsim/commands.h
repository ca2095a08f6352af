// The bvhsim subcommands (docs/cli.md). Each returns the process exit status:
// 0 success, 1 a verification mismatch (trace replay), 2 bad usage or bad input, with a
// one-line reason on stderr.
#pragma once

#include <span>
#include <string_view>

namespace bvhsim::cli {

using Args = std::span<const std::string_view>;

struct Command {
    std::string_view name;
    std::string_view summary;
    int (*run)(Args args);  // args exclude the program and command names
};

int run_isa(Args args);
int run_scenes(Args args);
int run_bvh(Args args);
int run_traverse(Args args);
int run_render(Args args);
int run_sweep(Args args);
int run_trace(Args args);
int run_timing(Args args);
int run_visits(Args args);
int run_schema(Args args);

// The table main.cpp dispatches from, in the order `bvhsim --help` lists them.
std::span<const Command> commands();

}  // namespace bvhsim::cli
