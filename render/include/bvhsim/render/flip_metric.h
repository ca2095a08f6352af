// flip_metric.h: mean FLIP (Andersson et al. 2020; NVIDIA's recommended single number,
// Andersson et al.'s recommendation) through NVIDIA's flip-evaluator Python package: the renderer
// writes PNGs, runs scripts/flip_mean.py on them and reads its JSON answer (never scraped text).
// LDR-FLIP on the sRGB PNGs a person looks at, 67 pixels per degree (the default).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace bvhsim::render {

struct FlipResult {
    std::vector<std::optional<double>> means;  ///< one per test image; nullopt when unavailable
    std::string warning;                       ///< why FLIP is missing, empty when it ran
};

/// One comparison: every test image against the reference (PNGs, or EXRs with `hdr`).
struct FlipJob {
    std::string reference;
    std::vector<std::string> tests;
    std::string map_dir;  ///< when set, each FLIP error map goes there as flip_<test file name>
    bool hdr = false;
};

/// Runs every job in one Python process (one start for all), its comparisons side by side on
/// the usable CPUs (scripts/flip_mean.py; the means do not depend on it). Never throws for a
/// missing Python or package: each result then holds nullopt means and the warning. A FLIP that ran
/// and failed (an image it cannot read, an error map it cannot write) throws
/// std::runtime_error with its one-line reason.
std::vector<FlipResult> flip_jobs(const std::vector<FlipJob>& jobs);

/// The script: $BVHSIM_FLIP_SCRIPT, else <source dir>/scripts/flip_mean.py (compile-time).
std::string flip_script_path();

/// Mean FLIP of each test PNG against the reference PNG; with map_dir, writes each FLIP error
/// map (magma) as map_dir/flip_<test file name>. With `hdr`, the files are linear EXRs and
/// HDR-FLIP runs (its default exposure range and ACES tone mapper). Never throws for a
/// missing Python or package.
FlipResult flip_means(const std::string& reference_png, const std::vector<std::string>& test_pngs,
                      const std::string& map_dir = "", bool hdr = false);

}  // namespace bvhsim::render
