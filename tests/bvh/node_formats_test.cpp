// Tests of the node formats (docs/bvh_formats.md): radv is the original image; amdvlk's bytes
// per triangle are pinned per built-in scene; every format validates; the validator catches a
// corrupted box16 box, a broken pair and a wrong range record.
#include <gtest/gtest.h>

#include <cstring>
#include <span>

#include "bvh_layout.h"
#include "bvhsim/bvh/build_bvh.h"
#include "bvhsim/bvh/bvh_statistics.h"
#include "bvhsim/bvh/bvh_validator.h"
#include "bvhsim/scene/builtin_scenes.h"
#include "bvhsim/scene/fingerprint.h"
#include "bvhsim/scene/scene_source.h"

namespace bvhsim::bvh {
namespace {

BvhImage build(const scene::Scene& scene, const NodeFormat& format) {
    BuildConfig config;
    config.format = format;
    return build_bvh(scene, config).image;
}

TEST(NodeFormatNames, PresetsAndSettingsRoundTrip) {
    EXPECT_EQ(format_name(radv_format()), "radv");
    EXPECT_EQ(format_name(amdvlk_format()), "amdvlk");
    NodeFormat leaf;
    leaf.box16 = Box16Mode::kLeaf;
    leaf.triangle_pairs = true;
    EXPECT_EQ(format_name(leaf), "box16=leaf,pairs=on");
    NodeFormat mixed;
    mixed.box16 = Box16Mode::kMixed;
    mixed.box16_threshold = 1.25f;
    EXPECT_EQ(format_name(mixed), "box16=mixed:1.25,pairs=off");
    for (const NodeFormat& format : {radv_format(), amdvlk_format(), leaf, mixed})
        EXPECT_EQ(parse_format_name(format_name(format)), format);
    EXPECT_FALSE(parse_format_name("amd"));
    EXPECT_FALSE(parse_format_name("box16=some,pairs=on"));
    EXPECT_FALSE(parse_format_name("box16=mixed:x,pairs=on"));
}

TEST(NodeFormats, EveryFormatOfEverySmallSceneValidates) {
    NodeFormat leaf, all, dense_unpaired;
    leaf.box16 = Box16Mode::kLeaf;
    all.box16 = Box16Mode::kAll;
    all.triangle_pairs = true;
    dense_unpaired.collapse = WideCollapse::kDense;
    for (const scene::BuiltinScene& builtin : scene::builtin_scenes()) {
        if (builtin.large) continue;
        const scene::Scene scene = builtin.generate();
        for (const NodeFormat& format : {amdvlk_format(), leaf, all, dense_unpaired}) {
            SCOPED_TRACE(std::string(builtin.name) + " " + format_name(format));
            const BvhImage image = build(scene, format);
            ValidationOptions options;
            options.scene = &scene;
            options.triangle_order = image.triangle_order;
            options.range_table_offset = image.range_table_offset;
            const ValidationReport report =
                validate_node_image(image.words, image.emissive, options);
            EXPECT_TRUE(report.ok()) << report.summary();
            // The same for any thread count.
            BuildConfig one;
            one.format = format;
            one.threads = 1;
            EXPECT_EQ(image_fingerprint(build_bvh(scene, one).image.words),
                      image_fingerprint(image.words));
        }
    }
}

// Node bytes (box and triangle nodes; range records apart), box16 and paired node counts of each
// format, pinned per small built-in scene (the comments give bytes per triangle, radv -> amdvlk;
// the courtyard and the city are in docs/bvh_formats.md). Re-pin only when the builder changes on
// purpose, and say why in the commit.
struct FormatPin {
    const char* scene;
    std::uint64_t radv_node_bytes, amdvlk_node_bytes, amdvlk_range_bytes, amdvlk_box16,
        amdvlk_paired;
};

TEST(NodeFormats, BytesPerTrianglePinned) {
    const FormatPin pins[] = {
        {"cornell", 33152, 12480, 1600, 50, 119},               // 128.50 -> 48.37 B/tri
        {"torus", 1521024, 547712, 68480, 2342, 6110},          // 123.44 -> 44.45 B/tri
        {"leaves", 1431808, 514880, 64384, 2185, 5614},         // 124.83 -> 44.89 B/tri
        {"deep", 48768, 41856, 5248, 54, 0},                    // 121.92 -> 104.64 B/tri
        {"loft", 109975808, 44718144, 5589824, 56701, 431506},  // 127.26 -> 51.75 B/tri
        {"single_triangle", 192, 192, 64, 0, 0},                // 192.00 -> 192.00 B/tri
    };
    for (const FormatPin& pin : pins) {
        SCOPED_TRACE(pin.scene);
        const scene::Scene scene = scene::load_scene(pin.scene);
        const BvhImage radv = build(scene, radv_format());
        const BvhImage amdvlk = build(scene, amdvlk_format());
        const BvhStatistics r = measure_bvh(radv.words, {}, radv.range_table_offset);
        const BvhStatistics a = measure_bvh(amdvlk.words, {}, amdvlk.range_table_offset);
        EXPECT_EQ(r.node_bytes, pin.radv_node_bytes);
        EXPECT_EQ(r.range_bytes, 0u);
        EXPECT_EQ(a.node_bytes, pin.amdvlk_node_bytes);
        EXPECT_EQ(a.range_bytes, pin.amdvlk_range_bytes);
        EXPECT_EQ(a.box16_nodes, pin.amdvlk_box16);
        EXPECT_EQ(a.paired_nodes, pin.amdvlk_paired);
        EXPECT_EQ(a.triangles, scene.triangle_count());
        if (scene.triangle_count() > 1) {
            EXPECT_LT(a.bytes_per_triangle, r.bytes_per_triangle);
        }
    }
}

class FormatCorruption : public ::testing::Test {
  protected:
    void SetUp() override {
        m_scene = scene::load_scene("loft");
        NodeFormat format = amdvlk_format();
        format.box16 = Box16Mode::kAll;
        m_image = build(m_scene, format);
    }
    void expect_violation(std::span<const std::uint32_t> words, const std::string& text) {
        ValidationOptions options;
        options.scene = &m_scene;
        options.triangle_order = m_image.triangle_order;
        options.range_table_offset = m_image.range_table_offset;
        const ValidationReport report = validate_node_image(words, m_image.emissive, options);
        ASSERT_FALSE(report.ok()) << "not caught: " << text;
        bool found = false;
        for (const Violation& v : report.violations)
            found = found || v.message.find(text) != std::string::npos;
        EXPECT_TRUE(found) << "expected '" << text << "', got " << report.summary();
    }
    // The first node (depth first) holding a child pointer of `type`: its word and the slot.
    std::pair<std::uint64_t, int> find_child(std::uint32_t type) const {
        std::vector<std::uint32_t> stack = {BVH_NODE_BOX32};
        while (!stack.empty()) {
            const std::uint32_t node = stack.back();
            stack.pop_back();
            const std::uint64_t w = bvh_node_byte_offset(node) / 4;
            for (int i = 0; i < 4; ++i) {
                const std::uint32_t child = m_image.words[w + i];
                if (child == BVH_INVALID_NODE) continue;
                if (bvh_node_type(child) == type) return {w, i};
                if (bvh_is_box_type(bvh_node_type(child))) stack.push_back(child);
            }
        }
        ADD_FAILURE() << "no child of type " << type;
        return {0, 0};
    }
    scene::Scene m_scene;
    BvhImage m_image;
};

TEST_F(FormatCorruption, TheImageIsValid) {
    check_node_image(m_image, &m_scene);
}

TEST_F(FormatCorruption, ShrunkenBox16Box) {
    const auto [w, i] = find_child(BVH_NODE_BOX16);
    auto words = m_image.words;
    const std::uint64_t box16 = bvh_node_byte_offset(words[w + i]) / 4;
    // Child 0's min.x: one half step up (inside the box) leaves a vertex outside it.
    std::uint32_t& word = words[box16 + BVH_BOX16_BOUNDS_WORD];
    const std::uint32_t min_x = word & 0xffffu;
    const std::uint32_t inward = min_x == 0x8000u    ? 0x0001u
                                 : (min_x & 0x8000u) ? min_x - 1
                                                     : min_x + 1;
    word = (word & 0xffff0000u) | (inward & 0xffffu);
    expect_violation(words, "fp16 box does not contain its subtree");
}

TEST_F(FormatCorruption, WrongRangeRecord) {
    const auto [w, i] = find_child(BVH_NODE_BOX16);
    auto words = m_image.words;
    const std::uint64_t record =
        bvh_range_record_word(m_image.range_table_offset / 4, words[w + i]);
    words[record + 1] += 1;
    expect_violation(words, "ends elsewhere");
}

TEST_F(FormatCorruption, StrayRangeRecord) {
    auto words = m_image.words;
    words[m_image.range_table_offset / 4] = 7;  // the root's slot: box32, no record
    expect_violation(words, "is not 0");
}

TEST_F(FormatCorruption, BrokenPairVertex) {
    const auto [w, i] = find_child(1u);
    auto words = m_image.words;
    const std::uint64_t node = bvh_node_byte_offset(words[w + i]) / 4;
    words[node + 9] = bvh_as_u32(bvh_as_f32(words[node + 9]) + 0.5f);  // V3.x
    expect_violation(words, "the pair does not share its edge");
}

// A pair takes one slot, its type 1 pointer; a second pointer to its node (here its triangle 0,
// in a sibling's place) reaches the node twice, as the two-slot pairs of old images did.
TEST_F(FormatCorruption, PairReferencedTwice) {
    const auto [w, i] = find_child(1u);
    auto words = m_image.words;
    const int sibling = i == 0 ? 1 : 0;
    ASSERT_NE(words[w + sibling], BVH_INVALID_NODE);
    words[w + sibling] = bvh_pair_triangle_0(words[w + i]);
    expect_violation(words, "node reached twice");
}

TEST_F(FormatCorruption, PairIdDword) {
    const auto [w, i] = find_child(1u);
    auto words = m_image.words;
    words[bvh_node_byte_offset(words[w + i]) / 4 + BVH_TRIANGLE_ID_WORD] = BVH_TRIANGLE_ID_IDENTITY;
    expect_violation(words, "ID dword");
}

TEST_F(FormatCorruption, Box16OverAnEmitter) {
    // Turn the box32 parent of an emitter into box16 by its pointer: its decoded boxes and mask
    // then break; the emitter check names it.
    scene::Scene scene = scene::load_scene("cornell");
    NodeFormat all;
    all.box16 = Box16Mode::kAll;
    const BvhImage image = build(scene, all);
    ValidationOptions options;
    options.scene = &scene;
    options.triangle_order = image.triangle_order;
    options.range_table_offset = image.range_table_offset;
    // Mark every triangle emissive: each box16 node now sits over an emitter.
    std::vector<std::uint8_t> emissive(image.emissive.size(), 1);
    const ValidationReport report = validate_node_image(image.words, emissive, options);
    bool found = false;
    for (const Violation& v : report.violations)
        found = found || v.message.find("box16 node over an emitter") != std::string::npos;
    EXPECT_TRUE(found) << report.summary();
}

}  // namespace
}  // namespace bvhsim::bvh
