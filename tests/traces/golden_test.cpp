// The golden traces of traces/golden/ (small, with their node images embedded) replay to the
// same streams and counters, and the timing model gives the recorded answers: a change of the
// functional model, the format or the timing model shows here first. Regenerate the
// expectations deliberately with scripts/make_golden_expectations.py.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "bvhsim/timing/time_frame.h"
#include "bvhsim/traces/trace_frame.h"
#include "bvhsim/traces/trace_reader.h"
#include "bvhsim/traces/trace_replay.h"
#include "bvhsim/traversal/traversal_backend.h"

namespace bvhsim::traces {
namespace {

namespace fs = std::filesystem;

// Integers exactly, floating-point values to 1e-9 relative, objects key by key.
void expect_same(const nlohmann::json& expected, const nlohmann::json& actual,
                 const std::string& where) {
    if (expected.is_object()) {
        for (const auto& [key, value] : expected.items()) {
            ASSERT_TRUE(actual.contains(key)) << where << "." << key;
            expect_same(value, actual[key], where + "." + key);
        }
    } else if (expected.is_number_float()) {
        EXPECT_NEAR(expected.get<double>(), actual.get<double>(),
                    1e-9 * std::max(1.0, std::abs(expected.get<double>())))
            << where;
    } else {
        EXPECT_EQ(expected, actual) << where;
    }
}

TEST(GoldenTraces, ReplayAndTimeAsRecorded) {
    const fs::path golden = fs::path(BVHSIM_SOURCE_DIR) / "traces" / "golden";
    size_t traces = 0;
    for (const auto& entry : fs::directory_iterator(golden)) {
        if (entry.path().extension() != ".trace") continue;
        ++traces;
        const std::string name = entry.path().filename().string();
        EXPECT_LT(fs::file_size(entry.path()), 1u << 20) << name << " must stay well under 1 MB";
        std::ifstream in(fs::path(entry.path()).replace_extension(".expected.json"));
        ASSERT_TRUE(in) << "no expectations for " << name;
        const nlohmann::json expected = nlohmann::json::parse(in);

        TraceReader reader(entry.path().string());
        ASSERT_TRUE(reader.image().has_value()) << name << " must embed its node image";
        TraceFrameBuilder frame("all");
        nlohmann::json by_type = nlohmann::json::object();
        const ReplayReport report =
            replay_trace(reader, *reader.image(), [&](const TraceBlock& block) {
                frame.add(block);
                auto& t = by_type[block.ray_type];
                if (t.is_null())
                    t = {{"rays", 0},
                         {"instructions", 0},
                         {"box_fetches", 0},
                         {"tri_fetches", 0},
                         {"proxies", 0}};
                const auto sums = traversal::total(block.counters);
                auto add = [&](const char* key, uint64_t value) {
                    t[key] = t[key].get<uint64_t>() + value;
                };
                add("rays", block.rays.size());
                add("instructions", block.stream_pointers.size());
                add("box_fetches", sums.box_fetches);
                add("tri_fetches", sums.tri_fetches);
                add("proxies", sums.proxies);
            });
        EXPECT_TRUE(report.ok()) << name << ": " << report.mismatched_rays << " rays differ";
        EXPECT_EQ(report.rays, expected["rays"].get<uint64_t>()) << name;
        EXPECT_EQ(report.instructions, expected["instructions"].get<uint64_t>()) << name;
        expect_same(expected["by_ray_type"], by_type, name + ":by_ray_type");
        // What `trace replay --timing --gpu-scale 1` reports, which the expectations were
        // written from (scripts/make_golden_expectations.py): the trace's dispatches as one
        // frame on the full GPU.
        timing::TimingConfig full_gpu;
        full_gpu.gpu_scale = 1.0;
        const nlohmann::json timing = timing::time_frame(frame.frame(), full_gpu).to_json();
        expect_same(expected["timing"], timing, name + ":timing");
    }
    EXPECT_GE(traces, 3u);
}

}  // namespace
}  // namespace bvhsim::traces
