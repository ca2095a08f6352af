// A render's timing: cycles per bounce (timing.by_bounce) add up to the frame's, under both
// density rules, and the tile frame of the density rule gives the same bits on any thread count
// and in pieces of any size.
#include <gtest/gtest.h>

#include <string>

#include "bvhsim/render/render_report.h"
#include "render_test_scenes.h"

namespace bvhsim::render {
namespace {

RenderSettings pt_settings() {
    RenderSettings s;
    s.mode = RenderMode::kPt;
    s.width = 32;
    s.height = 18;
    s.spp = 2;
    s.max_bounces = 3;
    s.policy.angle_degrees = 30.0f;
    return s;
}

RenderSettings ao_settings() {
    RenderSettings s;
    s.mode = RenderMode::kAo;
    s.width = 32;
    s.height = 18;
    s.spp = 2;
    s.ao_rays = 2;
    s.policy.angle_degrees = 30.0f;
    return s;
}

struct Timed {
    RenderResult exact, lod;
};

Timed render_pair(traversal::TimingDensity density, unsigned threads,
                  const RenderSettings& settings = pt_settings(), size_t piece_rays = 65536) {
    static const timing::TimingConfig config;
    const test::TimedSetup timed{&config, density, 128 * 72, piece_rays,
                                 std::make_shared<TileTimingCache>()};
    const test::TestScene& t = test::builtin("torus");
    Timed out;
    out.lod = test::render_on(t, "cpu", settings, threads, timed);
    out.exact = test::render_on(t, "cpu", exact_settings(settings), threads, timed);
    return out;
}

TEST(RenderTiming, CyclesPerBounceSumToTheFrame) {
    for (auto density : {traversal::TimingDensity::kRun, traversal::TimingDensity::kFrame}) {
        SCOPED_TRACE(traversal::timing_density_name(density));
        const Timed r = render_pair(density, 2);
        ASSERT_TRUE(r.exact.timing && r.lod.timing);
        const nlohmann::ordered_json bounces = by_bounce_json(r.exact, r.lod);
        ASSERT_GE(bounces.size(), 3u);  // camera and at least two more bounces
        uint64_t exact = 0, lod = 0;
        for (const auto& b : bounces) {
            exact += b["cycles_exact"].get<uint64_t>();
            lod += b["cycles_lod"].get<uint64_t>();
        }
        EXPECT_EQ(exact, r.exact.timing->total_cycles);
        EXPECT_EQ(lod, r.lod.timing->total_cycles);
        EXPECT_EQ(bounces[0]["relative_cycles"].get<double>(), 1.0);  // camera rays are exact
        EXPECT_EQ(r.exact.density["rule"], traversal::timing_density_name(density));
    }
}

TEST(RenderTiming, TheTileFrameTimesOtherRaysThanTheRunAndKeepsItsImage) {
    const Timed run = render_pair(traversal::TimingDensity::kRun, 2);
    const Timed tiles = render_pair(traversal::TimingDensity::kFrame, 2);
    EXPECT_EQ(tiles.lod.image.pixels, run.lod.image.pixels);  // the error side is the run's own
    EXPECT_EQ(tiles.lod.cost.total().rays, run.lod.cost.total().rays);
    EXPECT_NE(tiles.lod.timing->rays, run.lod.timing->rays);
    EXPECT_EQ(tiles.lod.density["frame_width"], 128);
}

TEST(RenderTiming, TileFrameSameBitsOnAnyThreadCount) {
    const Timed one = render_pair(traversal::TimingDensity::kFrame, 1);
    const Timed two = render_pair(traversal::TimingDensity::kFrame, 3);
    EXPECT_EQ(one.lod.timing->to_json().dump(), two.lod.timing->to_json().dump());
    EXPECT_EQ(one.exact.timing->to_json().dump(), two.exact.timing->to_json().dump());
    EXPECT_EQ(by_bounce_json(one.exact, one.lod).dump(), by_bounce_json(two.exact, two.lod).dump());
}

// A tile frame's passes go in pieces (RenderContext::tile_piece_rays) and its warm-up's lines
// are joined across them (timing::concatenate): pieces of 97 rays, which cut bands, warm-ups
// and waves anywhere, give the bits of pieces larger than the frame.
TEST(RenderTiming, TileFrameSameBitsInAnyPieceSize) {
    for (const RenderSettings& settings : {ao_settings(), pt_settings()}) {
        SCOPED_TRACE(settings.mode == RenderMode::kAo ? "ao" : "pt");
        const Timed whole = render_pair(traversal::TimingDensity::kFrame, 2, settings, 1 << 20);
        const Timed pieces = render_pair(traversal::TimingDensity::kFrame, 2, settings, 97);
        ASSERT_GT(whole.lod.density["warm_pixels"].get<size_t>(), 97u);
        EXPECT_EQ(whole.lod.timing->to_json().dump(), pieces.lod.timing->to_json().dump());
        EXPECT_EQ(whole.exact.timing->to_json().dump(), pieces.exact.timing->to_json().dump());
        EXPECT_EQ(by_bounce_json(whole.exact, whole.lod).dump(),
                  by_bounce_json(pieces.exact, pieces.lod).dump());
        EXPECT_EQ(whole.lod.image.pixels, pieces.lod.image.pixels);
    }
}

}  // namespace
}  // namespace bvhsim::render
