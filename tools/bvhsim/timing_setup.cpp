#include "timing_setup.h"

#include <cmath>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace bvhsim::cli {

void add_timing_options(OptionParser& options, bool allow_off) {
    options.value("timing-config", "F",
                  "timing model configuration (JSON; default: RDNA2-like, "
                  "isa_model/timing/rdna2_default.json)");
    options.value(
        "gpu-scale", "auto|F",
        "fraction of the GPU modeled: auto (default) sizes it to the timed rays' share of "
        "a 1920x1080 frame (see --timing-density); 1 = the full GPU");
    if (allow_off) {
        options.flag("no-timing", "skip the timing model (no modeled cycles)");
        options.flag("sensitivity",
                     "also time exact and LOD with each assumed timing parameter at the ends of "
                     "its range (the band of relative cycles)");
    }
}

void add_density_option(OptionParser& options) {
    options.value("timing-density", "frame|run",
                  "rays the timing model times: frame (default) times bands of the 1920x1080 "
                  "frame of the same camera, at its ray density, on the GPU share of the bands; "
                  "run times the run's own rays (the rule before)",
                  "frame");
}

traversal::TimingDensity timing_density_from(const OptionParser& options) {
    try {
        return traversal::parse_timing_density(options.get("timing-density"));
    } catch (const std::invalid_argument& error) {
        throw UsageError(std::string("--timing-density: ") + error.what());
    }
}

double parse_gpu_scale(const std::string& text) {
    if (text == "auto") return timing::kGpuScaleAuto;
    size_t used = 0;
    double value = 0.0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || !std::isfinite(value) || !(value > 0.0) || value > 64.0)
        throw UsageError("--gpu-scale must be auto or a number in (0, 64], got '" + text + "'");
    return value;
}

timing::TimingConfig load_timing_config(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw UsageError("--timing-config: cannot open '" + path + "'");
    try {
        return timing::TimingConfig::from_json(nlohmann::json::parse(in));
    } catch (const nlohmann::json::exception& error) {
        throw UsageError("--timing-config " + path + ": not valid JSON (" + error.what() + ")");
    } catch (const std::invalid_argument& error) {
        throw UsageError("--timing-config " + path + ": " + error.what());
    }
}

std::optional<timing::TimingConfig> timing_from(const OptionParser& options) {
    if (options.declares("no-timing") && options.flag_set("no-timing")) return std::nullopt;
    timing::TimingConfig config;
    if (options.has("timing-config")) config = load_timing_config(options.get("timing-config"));
    // --gpu-scale wins over the file's gpu.scale; without either it is "auto".
    if (options.has("gpu-scale")) config.gpu_scale = parse_gpu_scale(options.get("gpu-scale"));
    return config;
}

}  // namespace bvhsim::cli
