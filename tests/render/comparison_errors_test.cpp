// The report's metrics step (render/comparison_errors.h): which images each error compares,
// which FLIP result each takes (by its position in write_render_images' jobs), the seed means
// and 95 % intervals against a reference, and what becomes of a FLIP that did not run.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bvhsim/render/comparison_errors.h"

namespace bvhsim::render {
namespace {

RenderResult flat(float value) {
    RenderResult r;
    r.image = Image(4, 2, glm::vec3(value));
    return r;
}

struct Fixture {
    RenderResult exact = flat(0.5f), lod = flat(0.6f), noise = flat(0.45f);
    RenderComparison comparison() const {
        RenderComparison c;
        c.exact = &exact;
        c.lod = &lod;
        c.noise = &noise;
        return c;
    }
};

TEST(ComparisonErrors, LodAndNoiseFloorAreAgainstExactWithTheFirstJobsFlip) {
    const Fixture f;
    const ComparisonErrors e = measure_errors(f.comparison(), {FlipResult{{0.25, 0.125}, ""}});
    EXPECT_DOUBLE_EQ(e.lod.metrics.rmse, compare_images(f.exact.image, f.lod.image).rmse);
    EXPECT_NEAR(e.lod.metrics.rmse, 0.1, 1e-6);
    EXPECT_NEAR(e.noise_floor.metrics.rmse, 0.05, 1e-6);
    EXPECT_EQ(e.lod.flip_mean, 0.25);
    EXPECT_EQ(e.noise_floor.flip_mean, 0.125);
    EXPECT_TRUE(e.warnings.empty());
    EXPECT_FALSE(e.reference.has_value());
    const auto json = error_json(e.lod);
    EXPECT_EQ(json["flip_mean"].get<double>(), 0.25);
    EXPECT_EQ(json["relmse_eps"].get<double>(), kRelMseEpsilon);
}

TEST(ComparisonErrors, AFlipThatDidNotRunLeavesNullsAndOneWarning) {
    const Fixture f;
    const FlipResult missing{{std::nullopt, std::nullopt}, "FLIP not computed: no Python"};
    const ComparisonErrors e = measure_errors(f.comparison(), {missing});
    EXPECT_FALSE(e.lod.flip_mean.has_value());
    EXPECT_FALSE(e.noise_floor.flip_mean.has_value());
    EXPECT_EQ(e.warnings, std::vector<std::string>{missing.warning});
    EXPECT_TRUE(error_json(e.noise_floor)["flip_mean"].is_null());
}

TEST(ComparisonErrors, ReferenceErrorsAreSeedMeansWithStudentTIntervals) {
    const Fixture f;
    const Image reference(4, 2, glm::vec3(0.5f));
    const RenderResult exact2 = flat(0.7f), lod2 = flat(0.4f), bias = flat(0.55f);
    ReferenceInputs in;
    in.reference = &reference;
    in.info = {64, 7, "key", true};
    in.exact = {&f.exact.image, &exact2.image};
    in.lod = {&f.lod.image, &lod2.image};
    in.bias = &bias.image;
    in.bias_spp = 16;
    RenderComparison c = f.comparison();
    c.reference = &in;
    // Job 2: exact seeds, LOD seeds, bias; FLIP of the second LOD seed is missing.
    const FlipResult against_reference{{0.1, 0.3, 0.2, std::nullopt, 0.05}, ""};
    const ComparisonErrors e =
        measure_errors(c, {FlipResult{{0.25, 0.125}, ""}, against_reference});
    ASSERT_TRUE(e.reference.has_value());
    const ReferenceErrors& r = *e.reference;
    EXPECT_EQ(r.exact.seeds, 2u);
    EXPECT_NEAR(r.exact.rmse, (0.0 + 0.2) / 2, 1e-6);  // exact = reference, exact2 0.2 off
    EXPECT_NEAR(r.exact.mean_bias, (0.0 + 0.4) / 2, 1e-6);
    EXPECT_NEAR(*r.exact.flip_mean, 0.2, 1e-12);
    ASSERT_TRUE(r.exact.ci95.has_value());
    EXPECT_NEAR(r.exact.ci95->rmse, ci95_half_width({0.0, 0.2}), 1e-6);
    EXPECT_NEAR(*r.exact.ci95->flip_mean, ci95_half_width({0.1, 0.3}), 1e-12);
    EXPECT_FALSE(r.lod.flip_mean.has_value()) << "a seed without FLIP leaves the mean out";
    EXPECT_FALSE(r.lod.ci95->flip_mean.has_value());
    EXPECT_NEAR(r.lod.mean_bias, (0.2 - 0.2) / 2, 1e-6);
    ASSERT_TRUE(r.bias.has_value());
    EXPECT_EQ(r.bias->error.flip_mean, 0.05);
    EXPECT_NEAR(r.bias->mean_bias, 0.1, 1e-6);
    const auto json = reference_errors_json(r);
    EXPECT_EQ(json["reference"]["spp"].get<int>(), 64);
    EXPECT_TRUE(json["vs_reference"]["lod"]["flip_mean"].is_null());
    EXPECT_EQ(json["vs_reference"]["exact"]["seeds"].get<size_t>(), 2u);
    EXPECT_EQ(json["lod_bias"]["spp"].get<int>(), 16);
}

TEST(ComparisonErrors, OneSeedHasNoInterval) {
    const Fixture f;
    const Image reference(4, 2, glm::vec3(0.5f));
    ReferenceInputs in;
    in.reference = &reference;
    in.exact = {&f.exact.image};
    in.lod = {&f.lod.image};
    RenderComparison c = f.comparison();
    c.reference = &in;
    const ComparisonErrors e =
        measure_errors(c, {FlipResult{{0.25, 0.125}, ""}, FlipResult{{0.0, 0.2}, ""}});
    EXPECT_FALSE(e.reference->exact.ci95.has_value());
    EXPECT_FALSE(e.reference->bias.has_value());
    const auto json = reference_errors_json(*e.reference);
    EXPECT_TRUE(json["vs_reference"]["exact"]["ci95"].is_null());
    EXPECT_FALSE(json.contains("lod_bias"));
}

}  // namespace
}  // namespace bvhsim::render
