// The trace format (traces/FORMAT.md): round trip, rejection of truncated, corrupted,
// wrong-version and wrong-fingerprint traces, and replay (traces/FORMAT.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "bvhsim/bvh/build_bvh.h"
#include "bvhsim/scene/builtin_scenes.h"
#include "bvhsim/traces/trace_reader.h"
#include "bvhsim/traces/trace_replay.h"
#include "bvhsim/traces/trace_writer.h"
#include "bvhsim/traversal/ray_batches.h"

namespace bvhsim::traces {
namespace {

namespace fs = std::filesystem;

struct Recorded {
    scene::Scene scene;
    bvh::BvhImage image;
    std::vector<BvhTraversalRay> rays;
    traversal::TraversalResult result;
};

const Recorded& cornell(const std::string& backend = "cpu") {
    static std::map<std::string, Recorded> cache;
    auto it = cache.find(backend);
    if (it != cache.end()) return it->second;
    Recorded r;
    r.scene = scene::make_cornell_scene();
    r.image = bvh::build_bvh(r.scene).image;
    r.rays = traversal::camera_rays(r.scene.camera, 40, 30, {3, 0, 0, 0});
    for (size_t i = 0; i < r.rays.size(); i += 2) {  // half of them with a cone
        r.rays[i].lod_tan = 0.5f;
        r.rays[i].flags |= BVH_RAY_LOD;
    }
    traversal::TraversalOptions options;
    options.record_streams = true;
    traversal::make_backend(backend)->trace({r.image.words, BVH_NODE_BOX32}, r.rays, options,
                                            r.result);
    return cache.emplace(backend, std::move(r)).first->second;
}

fs::path temp_path(const std::string& name) {
    const fs::path dir = fs::path(BVHSIM_BINARY_DIR) / "test_tmp" / "traces";
    fs::create_directories(dir);
    return dir / name;
}

fs::path write_trace(const std::string& name, const Recorded& r, bool embed = true,
                     size_t batches = 2) {
    const fs::path path = temp_path(name);
    TraceSettings settings;
    settings.image = r.image.words;
    settings.embed_image = embed;
    settings.options.record_streams = true;
    settings.settings = {{"scene", "cornell"}};
    TraceWriter writer(path.string(), settings);
    for (size_t b = 0; b < batches; ++b)
        writer.write_batch(b ? "ao" : "camera", static_cast<uint32_t>(b), r.rays, r.result);
    writer.finish();
    return path;
}

std::vector<uint8_t> bytes_of(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}
void write_bytes(const fs::path& path, const std::vector<uint8_t>& bytes) {
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

// Reads every block; throws TraceError on any defect.
uint64_t read_all(const fs::path& path) {
    TraceReader reader(path.string());
    TraceBlock block;
    uint64_t rays = 0;
    while (reader.next(block)) rays += block.rays.size();
    return rays;
}

TEST(Trace, RoundTripKeepsEveryRecord) {
    const Recorded& r = cornell();
    const fs::path path = write_trace("round_trip.trace", r);
    TraceReader reader(path.string());
    ASSERT_TRUE(reader.image().has_value());
    EXPECT_TRUE(std::ranges::equal(*reader.image(), r.image.words));
    EXPECT_EQ(reader.settings()["scene"], "cornell");
    TraceBlock block;
    for (int b = 0; b < 2; ++b) {
        ASSERT_TRUE(reader.next(block));
        EXPECT_EQ(block.ray_type, b ? "ao" : "camera");
        EXPECT_EQ(block.bounce, static_cast<uint32_t>(b));
        EXPECT_EQ(block.stream_pointers, r.result.stream_pointers);
        EXPECT_EQ(block.stream_offsets, r.result.stream_offsets);
        EXPECT_EQ(
            std::memcmp(block.rays.data(), r.rays.data(), r.rays.size() * sizeof(BvhTraversalRay)),
            0);
        EXPECT_EQ(std::memcmp(block.hits.data(), r.result.hits.data(),
                              r.rays.size() * sizeof(BvhTraversalHit)),
                  0);
    }
    EXPECT_FALSE(reader.next(block));
    EXPECT_EQ(reader.totals().rays, 2 * r.rays.size());
    EXPECT_FALSE(fs::exists(path.string() + ".partial"));
}

TEST(Trace, UnfinishedWriterLeavesNothing) {
    const fs::path path = temp_path("unfinished.trace");
    fs::remove(path);
    {
        TraceSettings settings;
        settings.image = cornell().image.words;
        TraceWriter writer(path.string(), settings);
        writer.write_batch("camera", 0, cornell().rays, cornell().result);
    }
    EXPECT_FALSE(fs::exists(path));
    EXPECT_FALSE(fs::exists(path.string() + ".partial"));
}

TEST(Trace, EveryTruncationIsRejected) {
    const auto bytes = bytes_of(write_trace("whole.trace", cornell()));
    const fs::path cut = temp_path("cut.trace");
    for (size_t size = 0; size < bytes.size(); size += std::max<size_t>(1, bytes.size() / 97)) {
        write_bytes(cut, std::vector<uint8_t>(bytes.begin(), bytes.begin() + size));
        EXPECT_THROW(read_all(cut), TraceError) << "truncated to " << size << " bytes";
    }
    write_bytes(cut, std::vector<uint8_t>(bytes.begin(), bytes.end() - 1));
    EXPECT_THROW(read_all(cut), TraceError);
}

TEST(Trace, EveryBitFlipIsRejected) {
    const auto bytes = bytes_of(write_trace("flip.trace", cornell(), false));
    const fs::path flipped = temp_path("flipped.trace");
    for (size_t at = 0; at < bytes.size(); at += std::max<size_t>(1, bytes.size() / 211)) {
        for (int bit : {0, 5}) {
            auto copy = bytes;
            copy[at] ^= static_cast<uint8_t>(1u << bit);
            write_bytes(flipped, copy);
            EXPECT_THROW(read_all(flipped), TraceError) << "bit " << bit << " of byte " << at;
        }
    }
    auto extra = bytes;
    extra.push_back(0);
    write_bytes(flipped, extra);
    EXPECT_THROW(read_all(flipped), TraceError) << "trailing bytes";
}

size_t open_file_descriptors() {
    return static_cast<size_t>(
        std::distance(fs::directory_iterator("/proc/self/fd"), fs::directory_iterator{}));
}

// A reader or writer whose constructor fails closes its file (no destructor runs for it): a
// long fuzzing run of corrupt traces ran out of file descriptors before.
TEST(Trace, AFailedOpenKeepsNoFileOpen) {
    const auto bytes = bytes_of(write_trace("header.trace", cornell()));
    const fs::path broken = temp_path("broken_header.trace");
    write_bytes(broken, std::vector<uint8_t>(bytes.begin(), bytes.begin() + 20));
    const size_t before = open_file_descriptors();
    for (int i = 0; i < 50; ++i) EXPECT_THROW(TraceReader reader(broken.string()), TraceError);
    EXPECT_EQ(open_file_descriptors(), before);
}

TEST(Trace, WrongVersionIsRejectedWithItsNumber) {
    auto bytes = bytes_of(write_trace("version.trace", cornell()));
    bytes[8] = 3;  // major version 3
    const fs::path path = temp_path("version3.trace");
    write_bytes(path, bytes);
    try {
        read_all(path);
        FAIL() << "a version 3 trace was read";
    } catch (const TraceError& error) {
        EXPECT_NE(std::string(error.what()).find("version 3.0"), std::string::npos) << error.what();
    }
}

TEST(Trace, DispatchesAndRangeReadsRoundTrip) {
    const Recorded& r = cornell();
    const fs::path path = temp_path("dispatches.trace");
    TraceSettings settings;
    settings.image = r.image.words;
    settings.options.record_streams = true;
    const std::vector<RangeRead> reads = {{1, 0x1007u}, {5, 0x2007u}};
    {
        TraceWriter writer(path.string(), settings);
        writer.write_batch("camera", 0, r.rays, r.result);
        writer.write_batch("camera", 0, r.rays, r.result);  // the same pass: the same dispatch
        writer.write_batch("bounce", 1, r.rays, r.result, reads);
        const std::vector<RangeRead> unordered = {{5, 7u}, {1, 7u}};
        EXPECT_THROW(writer.write_batch("bounce", 1, r.rays, r.result, unordered), TraceError);
        writer.finish();
    }
    TraceReader reader(path.string());
    EXPECT_EQ(reader.header().version_major, 2);
    TraceBlock block;
    const uint32_t dispatches[] = {0, 0, 1};
    for (int b = 0; b < 3; ++b) {
        ASSERT_TRUE(reader.next(block));
        EXPECT_EQ(block.dispatch, dispatches[b]) << b;
        EXPECT_EQ(block.range_reads, b == 2 ? reads : std::vector<RangeRead>{}) << b;
        EXPECT_EQ(block.stream_pointers, r.result.stream_pointers);
    }
    EXPECT_FALSE(reader.next(block));
}

TEST(Trace, Version1TracesAreReadWithDerivedDispatches) {
    const fs::path golden =
        fs::path(BVHSIM_SOURCE_DIR) / "traces" / "golden" / "cornell_ao_t30.trace";
    TraceReader reader(golden.string());
    EXPECT_EQ(reader.header().version_major, 1);
    TraceBlock block;
    std::vector<std::pair<std::string, uint32_t>> seen;
    while (reader.next(block)) {
        seen.emplace_back(block.ray_type, block.dispatch);
        EXPECT_TRUE(block.range_reads.empty());
    }
    const std::vector<std::pair<std::string, uint32_t>> expected = {{"camera", 0}, {"ao", 1}};
    EXPECT_EQ(seen, expected);
}

TEST(Trace, ReplayMatchesAndChecksTheFingerprint) {
    const Recorded& r = cornell();
    TraceReader reader(write_trace("replay.trace", r).string());
    const ReplayReport report = replay_trace(reader, r.image.words);
    EXPECT_TRUE(report.ok());
    EXPECT_EQ(report.rays, 2 * r.rays.size());
    EXPECT_EQ(report.instructions, 2 * r.result.stream_pointers.size());
    auto other = r.image.words;
    other[40] ^= 1;
    TraceReader again(write_trace("replay2.trace", r).string());
    EXPECT_THROW(replay_trace(again, other), TraceError)
        << "a different node image must be refused";
}

TEST(Trace, ReplayReportsTheFirstDifferingInstruction) {
    Recorded r = cornell();
    const size_t ray = 17;
    const uint64_t at = r.result.stream_offsets[ray] + 1;
    ASSERT_LT(at, r.result.stream_offsets[ray + 1]);
    r.result.stream_pointers[at] ^= 0x40;  // a recorded stream the model would not produce
    TraceReader reader(write_trace("tampered.trace", r, true, 1).string());
    const ReplayReport report = replay_trace(reader, r.image.words);
    ASSERT_EQ(report.mismatched_rays, 1u);
    EXPECT_EQ(report.mismatches[0].ray, ray);
    EXPECT_EQ(report.mismatches[0].instruction, 1u);
}

TEST(Trace, TracesFromEitherBackendReplay) {
    for (const std::string& backend : traversal::backend_names()) {
        if (backend == "opencl" && !traversal::opencl_available()) continue;
        const Recorded& r = cornell(backend);
        TraceReader reader(write_trace("backend_" + backend + ".trace", r).string());
        EXPECT_TRUE(replay_trace(reader, r.image.words).ok()) << backend;
        EXPECT_EQ(r.result.stream_pointers, cornell("cpu").result.stream_pointers) << backend;
    }
}

}  // namespace
}  // namespace bvhsim::traces
