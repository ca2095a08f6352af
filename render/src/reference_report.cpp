#include "bvhsim/render/reference_report.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "bvhsim/render/flip_metric.h"
#include "bvhsim/render/metrics.h"

namespace bvhsim::render {
namespace fs = std::filesystem;
namespace {

// Two-sided 97.5 % quantiles of Student's t for 1..30 degrees of freedom.
constexpr double kStudentT975[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                   2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                   2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                   2.060,  2.056, 2.052, 2.048, 2.045, 2.042};

nlohmann::ordered_json optional_number(std::optional<double> value) {
    return value ? nlohmann::ordered_json(*value) : nlohmann::ordered_json(nullptr);
}

double mean(const std::vector<double>& values) {
    double sum = 0.0;
    for (double x : values) sum += x;
    return values.empty() ? 0.0 : sum / static_cast<double>(values.size());
}

// The mean (and from two seeds the 95 % interval) of the seeds' errors.
SeedErrors seed_errors(const std::vector<ImageErrorVsReference>& errors) {
    auto values = [&](auto get) {
        std::vector<double> out;
        for (const auto& e : errors) out.push_back(get(e));
        return out;
    };
    const auto rmse = values([](const ImageErrorVsReference& e) { return e.error.metrics.rmse; });
    const auto relmse =
        values([](const ImageErrorVsReference& e) { return e.error.metrics.relmse; });
    const auto bias = values([](const ImageErrorVsReference& e) { return e.mean_bias; });
    bool have_flip = true;
    for (const auto& e : errors) have_flip = have_flip && e.error.flip_mean.has_value();
    const auto flip =
        values([](const ImageErrorVsReference& e) { return e.error.flip_mean.value_or(0.0); });
    SeedErrors out;
    out.rmse = mean(rmse);
    out.relmse = mean(relmse);
    out.relmse_eps = errors.front().error.metrics.relmse_eps;
    out.mean_bias = mean(bias);
    if (have_flip) out.flip_mean = mean(flip);
    out.seeds = errors.size();
    if (errors.size() >= 2) {
        Ci95 ci;
        ci.rmse = ci95_half_width(rmse);
        ci.relmse = ci95_half_width(relmse);
        ci.mean_bias = ci95_half_width(bias);
        if (have_flip) ci.flip_mean = ci95_half_width(flip);
        out.ci95 = ci;
    }
    return out;
}

nlohmann::ordered_json seed_errors_json(const SeedErrors& e) {
    nlohmann::ordered_json out = {{"rmse", e.rmse},
                                  {"relmse", e.relmse},
                                  {"relmse_eps", e.relmse_eps},
                                  {"flip_mean", optional_number(e.flip_mean)},
                                  {"mean_bias", e.mean_bias},
                                  {"seeds", e.seeds}};
    if (!e.ci95) {
        out["ci95"] = nullptr;
    } else {
        out["ci95"] = {{"rmse", e.ci95->rmse},
                       {"relmse", e.ci95->relmse},
                       {"flip_mean", optional_number(e.ci95->flip_mean)},
                       {"mean_bias", e.ci95->mean_bias}};
    }
    return out;
}

void write_pair(const Image& image, const fs::path& dir, const std::string& base) {
    fs::create_directories((dir / base).parent_path());
    write_exr(image, (dir / (base + ".exr")).string());
    write_png(image, (dir / (base + ".png")).string());
}

}  // namespace

nlohmann::ordered_json error_json(const ImageError& error) {
    const ErrorMetrics& m = error.metrics;
    return {{"rmse", m.rmse},
            {"relmse", m.relmse},
            {"relmse_eps", m.relmse_eps},
            {"flip_mean", optional_number(error.flip_mean)}};
}

double ci95_half_width(const std::vector<double>& values) {
    const size_t n = values.size();
    if (n < 2) return 0.0;
    double mean = 0.0;
    for (double v : values) mean += v;
    mean /= static_cast<double>(n);
    double squares = 0.0;
    for (double v : values) squares += (v - mean) * (v - mean);
    const double sd = std::sqrt(squares / static_cast<double>(n - 1));
    const size_t dof = n - 1;
    const double t = dof <= std::size(kStudentT975) ? kStudentT975[dof - 1] : 1.96;
    return t * sd / std::sqrt(static_cast<double>(n));
}

namespace {

// The test images in the order of the FLIP job: exact seeds, LOD seeds, bias.
std::vector<std::pair<const Image*, std::string>> test_images(const ReferenceInputs& in) {
    std::vector<std::pair<const Image*, std::string>> tests;
    for (size_t i = 0; i < in.exact.size(); ++i)
        tests.emplace_back(in.exact[i], i == 0 ? "exact" : "seeds/exact_" + std::to_string(i));
    for (size_t i = 0; i < in.lod.size(); ++i)
        tests.emplace_back(in.lod[i], i == 0 ? "lod" : "seeds/lod_" + std::to_string(i));
    if (in.bias) tests.emplace_back(in.bias, "lod_bias");
    return tests;
}

}  // namespace

FlipJob write_reference_images(const ReferenceInputs& in, const fs::path& dir) {
    write_pair(*in.reference, dir, "reference");
    // HDR-FLIP for path tracing's unbounded radiance, LDR-FLIP of the display image for AO.
    FlipJob job;
    job.hdr = in.mode == RenderMode::kPt;
    const std::string ext = job.hdr ? ".exr" : ".png";
    job.reference = (dir / ("reference" + ext)).string();
    for (const auto& [image, base] : test_images(in)) {
        // exact and lod (seed 0) are the directory's own exact/lod images, written already.
        if (base != "exact" && base != "lod") write_pair(*image, dir, base);
        job.tests.push_back((dir / (base + ext)).string());
    }
    return job;
}

ReferenceErrors reference_errors(const ReferenceInputs& in, const FlipResult& flip,
                                 std::vector<std::string>& warnings) {
    const Image& reference = *in.reference;
    const auto tests = test_images(in);
    if (!flip.warning.empty() &&
        std::find(warnings.begin(), warnings.end(), flip.warning) == warnings.end())
        warnings.push_back(flip.warning);
    std::vector<ImageErrorVsReference> errors;
    for (size_t i = 0; i < tests.size(); ++i)
        errors.push_back({{compare_images(reference, *tests[i].first),
                           i < flip.means.size() ? flip.means[i] : std::nullopt},
                          mean_bias(reference, *tests[i].first)});
    const auto first_lod = errors.begin() + static_cast<std::ptrdiff_t>(in.exact.size());
    const auto end_lod = first_lod + static_cast<std::ptrdiff_t>(in.lod.size());
    ReferenceErrors out;
    out.info = in.info;
    out.exact = seed_errors({errors.begin(), first_lod});
    out.lod = seed_errors({first_lod, end_lod});
    if (in.bias) out.bias = errors.back();
    out.bias_spp = in.bias_spp;
    return out;
}

nlohmann::ordered_json reference_errors_json(const ReferenceErrors& e) {
    nlohmann::ordered_json out;
    out["reference"] = {{"spp", e.info.spp},
                        {"seed", e.info.seed},
                        {"key", e.info.key},
                        {"reused", e.info.reused},
                        {"image", "reference.exr"}};
    out["vs_reference"] = {{"exact", seed_errors_json(e.exact)}, {"lod", seed_errors_json(e.lod)}};
    if (e.bias) {
        nlohmann::ordered_json bias = {{"spp", e.bias_spp}};
        const nlohmann::ordered_json error = error_json(e.bias->error);
        for (const auto& [key, value] : error.items()) bias[key] = value;
        bias["mean_bias"] = e.bias->mean_bias;
        out["lod_bias"] = bias;
    }
    return out;
}

}  // namespace bvhsim::render
