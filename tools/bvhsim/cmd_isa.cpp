// bvhsim isa --in F.jsonl: evaluates one instruction per JSON line (docs/cli.md).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "cli_args.h"
#include "isa_vector_json.h"

namespace bvhsim::cli {

int run_isa(Args args) {
    OptionParser options("isa", "--in F.jsonl [--decode]");
    options.value("in", "FILE", "JSON lines, one instruction each; - reads stdin")
        .flag("decode", "add a \"decoded\" object reading the words as a shader would");
    if (!options.parse(args)) return 0;
    if (!options.has("in")) throw UsageError("--in is required (see bvhsim isa --help)");

    const std::string path = options.get("in");
    std::ifstream file;
    if (path != "-") {
        file.open(path);
        if (!file) throw std::runtime_error("cannot open '" + path + "'");
    }
    std::istream& in = path == "-" ? std::cin : file;
    const bool decode = options.flag_set("decode");

    int errors = 0;
    std::string line;
    for (long line_number = 1; std::getline(in, line); ++line_number) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank line
        try {
            const IsaVector vector = parse_isa_vector(line);
            std::cout << format_isa_result(vector, evaluate(vector), decode) << '\n';
        } catch (const std::invalid_argument& error) {
            ++errors;
            const std::string reason = "line " + std::to_string(line_number) + ": " + error.what();
            std::cout << format_isa_error(reason) << '\n';
            std::fprintf(stderr, "bvhsim isa: %s\n", reason.c_str());
        }
    }
    if (in.bad()) throw std::runtime_error("read error on '" + path + "'");
    std::cout.flush();
    return errors ? 2 : 0;
}

}  // namespace bvhsim::cli
