// bvhsim schema [--out FILE] | --check FILE [--shape NAME]: writes the output files' JSON
// Schema (every field with its unit and doc, output_schema.h), or checks a written file
// against its shape (docs/cli.md).
#include <cstdio>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "bvhsim/render/output_dir.h"
#include "cli_args.h"
#include "commands.h"
#include "output_schema.h"

namespace bvhsim::cli {
namespace {

int check_file(const std::string& path, std::string shape_name) {
    if (shape_name.empty()) shape_name = document_shape(path);
    if (shape_name.empty())
        throw UsageError("--check " + path + ": no shape for this file name; give --shape");
    std::ifstream in(path);
    if (!in) throw UsageError("--check: cannot read " + path);
    const nlohmann::json value = nlohmann::json::parse(in, nullptr, false);
    if (value.is_discarded()) throw UsageError("--check: " + path + " is not JSON");
    const auto violations = output_registry().violations(value, shape_name);
    for (const auto& violation : violations)
        std::fprintf(stderr, "%s: %s\n", path.c_str(), violation.c_str());
    if (!violations.empty()) return 1;
    std::printf("%s conforms to %s\n", path.c_str(), shape_name.c_str());
    return 0;
}

}  // namespace

int run_schema(Args args) {
    OptionParser options("schema", "[--out FILE] | --check FILE [--shape NAME]");
    options.value("out", "FILE", "write the JSON Schema here (default: standard output)")
        .value("check", "FILE",
               "check a written file (stats.json, timing.json, table.json, visits.json, why.json) "
               "against its shape")
        .value("shape", "NAME", "the shape to check against (default: from the file name)");
    if (!options.parse(args)) return 0;
    if (options.has("check")) {
        if (options.has("out")) throw UsageError("give --out or --check, not both");
        return check_file(options.get("check"), options.has("shape") ? options.get("shape") : "");
    }
    const std::string text = output_registry().json_schema(output_documents()).dump(2) + "\n";
    if (!options.has("out")) {
        std::cout << text;
        return 0;
    }
    render::write_file_atomically(options.get("out"), text, "schema");
    return 0;
}

}  // namespace bvhsim::cli
