// bvhsim visits: node-visit statistics reports, i.e. where the node fetches go (by depth, by
// ray outcome, on origin-holding boxes, on the hot top of the BVH) and where the LOD
// extension saves them, for a live workload or render (exact and LOD side by side) or for
// recorded traces (docs/visits.md).
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "bvhsim/render/output_dir.h"
#include "bvhsim/render/script_locator.h"
#include "bvhsim/visits/visit_report.h"
#include "bvhsim/visits/why_line.h"
#include "cli_args.h"
#include "ray_workloads.h"
#include "visits_runs.h"

namespace bvhsim::cli {
namespace {

namespace fs = std::filesystem;

std::string shell_quote(const std::string& text) {
    std::string out = "'";
    for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string plot_script() {
    const auto path = render::find_script("plot_visits.py", "BVHSIM_PLOT_VISITS_SCRIPT");
    return path ? path->string() : std::string("share/bvhsim/scripts/plot_visits.py");
}

// The last line `command` wrote on stderr, and its exit status (stdout discarded).
std::pair<std::string, int> run_script(const std::string& command) {
    std::FILE* pipe = popen((command + " 2>&1 >/dev/null").c_str(), "r");
    if (!pipe) return {"cannot start python3", 127};
    std::string text;
    char buffer[4096];
    for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, n);
    const int status = pclose(pipe);
    while (!text.empty() && text.back() == '\n') text.pop_back();
    const size_t line = text.rfind('\n');
    return {line == std::string::npos ? text : text.substr(line + 1),
            WIFEXITED(status) ? WEXITSTATUS(status) : 128};
}

// visits.json, why.json, then the pictures and index.html from scripts/plot_visits.py, all in
// a staged folder put in place whole. A script that cannot start (no python3 or matplotlib:
// exit 127 or 1) leaves the pictures out with a warning; one that ran and failed (exit 2: a
// write that failed) fails the command.
void write_out_dir(const fs::path& dir, const nlohmann::ordered_json& report,
                   const nlohmann::ordered_json& why, bool plots) {
    render::StagedDirectory staging(dir);
    const fs::path& staged = staging.path();
    render::write_file_atomically(staged / "visits.json", report.dump(2) + "\n", "report");
    render::write_file_atomically(staged / "why.json", why.dump(2) + "\n", "report");
    if (plots) {
        const std::string command = "python3 " + shell_quote(plot_script()) + " " +
                                    shell_quote((staged / "visits.json").string()) + " --out " +
                                    shell_quote(staged.string());
        const auto [line, status] = run_script(command);
        if (status == 2) throw std::runtime_error("pictures not written: " + line);
        if (status != 0)
            std::fprintf(stderr, "bvhsim visits: warning: pictures not written (%s failed)\n",
                         plot_script().c_str());
    }
    output::check_stdout();
    staging.commit();
}

void print_run(const char* name, const nlohmann::ordered_json& run) {
    const auto& t = run["totals"];
    std::printf("%-5s rays %llu  box fetches %llu  tri fetches %llu  proxies %llu", name,
                t["rays"].get<unsigned long long>(), t["box_fetches"].get<unsigned long long>(),
                t["tri_fetches"].get<unsigned long long>(), t["proxies"].get<unsigned long long>());
    if (t.contains("box_fetches_saved"))
        std::printf("  saved box %lld tri %lld", t["box_fetches_saved"].get<long long>(),
                    t["tri_fetches_saved"].get<long long>());
    std::printf("\n      miss fraction %.4f\n", run["rays"]["miss_fraction"].get<double>());
}

// The LOD run's proxy tests by depth (the depths where any was made): made, accepted (hits) and,
// under the coverage policy, passed by, with its coverage-table reads.
void print_lod_tests(const nlohmann::ordered_json& lod) {
    const auto& t = lod["totals"];
    std::printf(
        "      policy %s: LOD tests %llu, accepted %llu, passed by %llu, coverage reads %llu\n",
        lod["lod_policy"].get<std::string>().c_str(), t["lod_tests"].get<unsigned long long>(),
        t["proxies"].get<unsigned long long>(), t["proxy_passes"].get<unsigned long long>(),
        t["coverage_reads"].get<unsigned long long>());
    for (const auto& row : lod["by_depth"]) {
        if (row["lod_tests"].get<uint64_t>() == 0) continue;
        std::printf("      depth %2llu  tests %llu  accepted %llu  passed %llu\n",
                    row["depth"].get<unsigned long long>(),
                    row["lod_tests"].get<unsigned long long>(),
                    row["proxies"].get<unsigned long long>(),
                    row["proxy_passes"].get<unsigned long long>());
    }
}

void print_summary(const nlohmann::ordered_json& report, const nlohmann::ordered_json& why) {
    if (report.contains("exact")) print_run("exact", report["exact"]);
    if (report.contains("lod")) {
        print_run("lod", report["lod"]);
        print_lod_tests(report["lod"]);
    }
    std::printf("why: %s\n", why["why"].get<std::string>().c_str());
}

}  // namespace

int run_visits(Args args) {
    OptionParser options("visits",
                         "(--trace FILE [--exact-trace FILE] | workload or render options) "
                         "[--json] [--out DIR]");
    options.value("trace", "FILE", "a trace recorded with --embed-image by bvhsim trace record")
        .value("exact-trace", "FILE", "the exact trace of the same rays, beside --trace")
        .deprecated_alias("baseline-trace", "exact-trace")
        .value("hot-nodes", "N", "how many of the most fetched nodes to list", "20")
        .value("out", "DIR", "write visits.json, why.json, the pictures and index.html there")
        .flag("no-plots", "with --out: the JSON files only")
        .flag("json", "print the report as JSON");
    add_workload_options(options);
    add_render_run_options(options);
    if (!options.parse(args)) return 0;
    const long long hot = options.get_int_in("hot-nodes", 0, 100000);
    VisitRuns runs;
    try {
        if (options.has("trace")) {
            if (options.has("mode")) throw UsageError("--mode needs a live run, not --trace");
            const std::string exact = options.get("exact-trace");
            runs = trace_runs(options.get("trace"), options.has("exact-trace") ? &exact : nullptr,
                              threads_from(options));
        } else {
            if (options.has("exact-trace")) throw UsageError("--exact-trace needs --trace");
            runs = live_runs(options);
        }
    } catch (const visits::VisitMismatch& mismatch) {
        std::fprintf(stderr, "bvhsim visits: %s\n", mismatch.what());
        return 1;  // as trace replay: the record does not reproduce
    }
    visits::ReportOptions report_options;
    report_options.hot_nodes = static_cast<size_t>(hot);
    const BvhNodeMemory memory{runs.image.data(), runs.image.size(), nullptr, 0};
    nlohmann::ordered_json report;
    report["source"] = runs.source;
    report.update(visits::visits_report(runs.exact ? &*runs.exact : nullptr,
                                        runs.lod ? &*runs.lod : nullptr, memory, report_options));
    if (report.contains("lod")) report["lod"]["lod_policy"] = runs.lod_policy;
    const nlohmann::ordered_json why = visits::why_json(report, runs.label);
    report["why"] = why["why"];
    // Printed first: a standard output that fails keeps --out from being put in place.
    if (options.flag_set("json"))
        std::cout << report.dump(2) << '\n';
    else
        print_summary(report, why);
    if (options.has("out"))
        write_out_dir(options.get("out"), report, why, !options.flag_set("no-plots"));
    return 0;
}

}  // namespace bvhsim::cli
