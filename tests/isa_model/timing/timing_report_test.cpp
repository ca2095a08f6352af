// TimingReport's JSON keys (docs/cli.md), derived values, the side-by-side comparison
// and input validation.
#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bvhsim/timing/frame_comparison.h"
#include "timing_test_util.h"

namespace bvhsim::timing {
namespace {

using json = nlohmann::json;
using test::box32;
using test::random_rays;

TEST(TimingReport, StableKeys) {
    const json report =
        simulate(streams_from_rays(random_rays(1, 200, 20, 500)), TimingConfig{}).to_json();
    for (const char* pointer : {"/cycles/total",
                                "/cycles/per_ray",
                                "/time_seconds",
                                "/ra/busy_cycles",
                                "/ra/idle_cycles",
                                "/ra/utilisation",
                                "/cache/l0/hits",
                                "/cache/l0/misses",
                                "/cache/l1/hits",
                                "/cache/l1/misses",
                                "/cache/l2/hits",
                                "/cache/l2/misses",
                                "/cache/infinity_cache/hits",
                                "/cache/infinity_cache/misses",
                                "/cache/dram/accesses",
                                "/cache/unique_lines",
                                "/fetches/node_bytes",
                                "/simt_efficiency",
                                "/instructions/lane",
                                "/instructions/wave",
                                "/instructions/box",
                                "/instructions/triangle",
                                "/latency/alu",
                                "/latency/memory/dram",
                                "/latency/ra",
                                "/latency/total",
                                "/config/gpu/compute_units",
                                "/lod",
                                "/rays"}) {
        EXPECT_TRUE(report.contains(json::json_pointer(pointer))) << pointer;
    }
    EXPECT_TRUE(report["cycles"]["total"].is_number_unsigned());
}

TEST(TimingReport, DerivedValues) {
    TimingConfig config;
    config.compute_units = 2;
    config.gpu_scale = 1.0;  // both CUs ("auto" would size the GPU to these 100 rays)
    const TimingReport report = simulate(streams_from_rays(random_rays(2, 100, 10, 80)), config);
    const json out = report.to_json();
    const double total = static_cast<double>(report.total_cycles);
    EXPECT_DOUBLE_EQ(out["time_seconds"].get<double>(), total / 2.25e9);
    EXPECT_DOUBLE_EQ(out["cycles"]["per_ray"].get<double>(), total / 100.0);
    EXPECT_DOUBLE_EQ(out["ra"]["utilisation"].get<double>(),
                     static_cast<double>(report.lane_instructions) / (2.0 * total));
    EXPECT_DOUBLE_EQ(out["latency"]["total"].get<double>(),
                     static_cast<double>(report.latency.total()) /
                         static_cast<double>(report.wave_instructions));
    EXPECT_EQ(out["config"], config.to_json());
}

TEST(TimingReport, CompareBaselineAndLod) {
    const auto rays = random_rays(3, 300, 20, 1000);
    auto culled = rays;
    for (auto& ray : culled) ray.resize((ray.size() + 1) / 2);
    const TimingReport baseline = simulate(streams_from_rays(rays, false), TimingConfig{});
    const TimingReport lod = simulate(streams_from_rays(culled, true), TimingConfig{});
    const json both = compare_reports(baseline, lod);
    EXPECT_EQ(both["baseline"], baseline.to_json());
    EXPECT_EQ(both["lod"], lod.to_json());
    EXPECT_DOUBLE_EQ(
        both["relative"]["cycles"].get<double>(),
        static_cast<double>(lod.total_cycles) / static_cast<double>(baseline.total_cycles));
    EXPECT_DOUBLE_EQ(both["relative"]["lane_instructions"].get<double>(),
                     static_cast<double>(lod.lane_instructions) /
                         static_cast<double>(baseline.lane_instructions));
    EXPECT_LT(both["relative"]["node_fetches"].get<double>(), 1.0);
    const TimingReport empty = simulate(streams_from_rays({}), TimingConfig{});
    EXPECT_TRUE(compare_reports(empty, lod)["relative"]["cycles"].is_null());
}

TEST(TimingReport, TheExactFrameIsExactBesideTheDeprecatedBaseline) {
    const auto rays = random_rays(3, 100, 20, 1000);
    const TimingReport exact = simulate(streams_from_rays(rays, false), TimingConfig{});
    const TimingReport lod = simulate(streams_from_rays(rays, true), TimingConfig{});
    const json both = compare_reports(exact, lod);
    EXPECT_EQ(both["exact"], exact.to_json());
    EXPECT_EQ(both["baseline"], both["exact"]);
    const json report = comparison_json(lod, &exact);
    EXPECT_EQ(report["exact"], exact.to_json());
    EXPECT_EQ(report["baseline"], report["exact"]);
    EXPECT_FALSE(comparison_json(lod, nullptr).contains("exact"));
}

TEST(TimingReport, MalformedStreamsAreRejected) {
    InstructionStreams streams;
    EXPECT_THROW(simulate(streams, TimingConfig{}), std::invalid_argument);  // no offsets
    streams = streams_from_rays({{box32(0)}, {box32(128)}});
    streams.offsets.back() = 3;
    EXPECT_THROW(simulate(streams, TimingConfig{}), std::invalid_argument);
    streams = streams_from_rays({{box32(0)}, {box32(128)}});
    streams.offsets[1] = 5;
    EXPECT_THROW(simulate(streams, TimingConfig{}), std::invalid_argument);
    streams = streams_from_rays({{box32(0)}});
    streams.base_address = ~0ull - 100;
    EXPECT_THROW(simulate(streams, TimingConfig{}), std::invalid_argument);
    TimingConfig bad;
    bad.compute_units = 0;
    EXPECT_THROW(simulate(streams_from_rays({{box32(0)}}), bad), std::invalid_argument);
}

TEST(TimingReport, BaseAddressMovesLineBoundaries) {
    // A box32 at byte 0 is one line; 64 bytes further on it straddles two.
    const auto rays = std::vector<std::vector<uint32_t>>{{box32(0)}};
    EXPECT_EQ(simulate(streams_from_rays(rays, false, 0), TimingConfig{}).unique_lines, 1u);
    EXPECT_EQ(simulate(streams_from_rays(rays, false, 64), TimingConfig{}).unique_lines, 2u);
    EXPECT_EQ(simulate(streams_from_rays(rays, false, 1 << 20), TimingConfig{}).unique_lines, 1u);
}

}  // namespace
}  // namespace bvhsim::timing
