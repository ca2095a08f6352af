// Tests of the node memory image validator (bvh/src/bvh_validator.cpp): it passes every
// built image and reports each kind of injected corruption.
#include <gtest/gtest.h>

#include <cstring>
#include <span>

#include "bvh_layout.h"
#include "bvhsim/bvh/build_bvh.h"
#include "bvhsim/bvh/bvh_validator.h"
#include "bvhsim/scene/builtin_scenes.h"
#include "bvhsim/scene/scene_source.h"

namespace bvhsim::bvh {
namespace {

TEST(Validator, EveryBuiltinSceneValidates) {
    for (const scene::BuiltinScene& builtin : scene::builtin_scenes()) {
        if (builtin.large) continue;  // the city: test_traversal_large (label "large")
        SCOPED_TRACE(std::string(builtin.name));
        const scene::Scene scene = builtin.generate();
        const BvhImage image = build_bvh(scene).image;
        ValidationOptions options;
        options.scene = &scene;
        options.triangle_order = image.triangle_order;
        const ValidationReport report = validate_node_image(image.words, image.emissive, options);
        EXPECT_TRUE(report.ok()) << report.summary();
    }
}

class Corruption : public ::testing::Test {
  protected:
    void SetUp() override {
        m_scene = scene::load_scene("cornell");
        m_image = build_bvh(m_scene).image;
        ASSERT_EQ(bvh_node_type(m_image.words[0]), BVH_NODE_BOX32);  // the root has a box child
    }
    /// Validates `words` and expects a violation whose message contains `text`.
    void expect_violation(std::span<const std::uint32_t> words, const std::string& text) {
        ValidationOptions options;
        options.scene = &m_scene;
        options.triangle_order = m_image.triangle_order;
        const ValidationReport report = validate_node_image(words, m_image.emissive, options);
        ASSERT_FALSE(report.ok()) << "not caught: " << text;
        bool found = false;
        for (const Violation& v : report.violations)
            found = found || v.message.find(text) != std::string::npos;
        EXPECT_TRUE(found) << "expected '" << text << "', got " << report.summary();
    }
    std::size_t first_box_child_word() const { return bvh_node_byte_offset(m_image.words[0]) / 4; }
    std::size_t first_triangle_word() const {
        for (std::size_t w = 0;;) {
            const std::uint32_t child = m_image.words[w];
            if (bvh_node_type(child) == BVH_NODE_TRIANGLE_0) return bvh_node_byte_offset(child) / 4;
            w = bvh_node_byte_offset(child) / 4;
        }
    }
    scene::Scene m_scene;
    BvhImage m_image;
};

TEST_F(Corruption, ShrunkenChildBox) {
    auto words = m_image.words;
    const float max_x = bvh_as_f32(words[BVH_BOX32_BOUNDS_WORD + 3]);
    words[BVH_BOX32_BOUNDS_WORD + 3] = bvh_as_u32(max_x - 0.25f);
    expect_violation(words, "does not contain its subtree");
}

TEST_F(Corruption, NaNChildBox) {
    auto words = m_image.words;
    words[BVH_BOX32_BOUNDS_WORD + 1] = 0x7fc00000u;
    expect_violation(words, "does not contain its subtree");
}

TEST_F(Corruption, PointerOutOfRange) {
    auto words = m_image.words;
    words[1] = bvh_make_node_pointer(m_image.bytes() + 64, BVH_NODE_BOX32);
    expect_violation(words, "outside the image");
}

TEST_F(Corruption, PointerToANodeAlreadyReached) {
    auto words = m_image.words;
    words[1] = words[0];
    expect_violation(words, "reached twice");
}

TEST_F(Corruption, CycleBackToTheRoot) {
    auto words = m_image.words;
    words[first_box_child_word()] = BVH_NODE_BOX32;  // child 0 of the root's child -> the root
    expect_violation(words, "reached twice");
}

TEST_F(Corruption, InvalidNodeType) {
    auto words = m_image.words;
    words[0] = (words[0] & ~7u) | BVH_NODE_USER_0;
    expect_violation(words, "node type 6");
}

// A radv image has no range records, so a box16 pointer in it names no readable node.
TEST_F(Corruption, Box16WithoutRangeRecords) {
    auto words = m_image.words;
    words[0] = (words[0] & ~7u) | BVH_NODE_BOX16;
    expect_violation(words, "without a range record");
}

TEST_F(Corruption, RangeNotContiguous) {
    auto words = m_image.words;
    words[first_box_child_word() + BVH_BOX32_FIRST_TRIANGLE_WORD] += 1;
    expect_violation(words, "range");
}

TEST_F(Corruption, RootRangeNotEverything) {
    auto words = m_image.words;
    words[BVH_BOX32_TRIANGLE_COUNT_WORD] -= 1;
    expect_violation(words, "range");
}

TEST_F(Corruption, EmissiveMaskFlipped) {
    auto words = m_image.words;
    words[BVH_BOX32_EMISSIVE_MASK_WORD] ^= 1u;
    expect_violation(words, "emissive mask");
}

TEST_F(Corruption, PrimitiveIndexChanged) {
    auto words = m_image.words;
    const std::size_t t = first_triangle_word();
    words[t + BVH_TRIANGLE_PRIMITIVE_WORD] =
        (words[t + BVH_TRIANGLE_PRIMITIVE_WORD] + 1) % m_image.triangle_count();
    expect_violation(words, "more than once");
}

TEST_F(Corruption, TriangleLost) {
    auto words = m_image.words;
    // Drop the root's last child: its triangles become unreachable.
    int last = 3;
    while (words[last] == BVH_INVALID_NODE) --last;
    words[last] = BVH_INVALID_NODE;
    for (int k = 0; k < 6; ++k) words[BVH_BOX32_BOUNDS_WORD + 6 * last + k] = 0x7fc00000u;
    expect_violation(words, "not reachable");
}

TEST_F(Corruption, TriangleVertexMoved) {
    auto words = m_image.words;
    const std::size_t t = first_triangle_word();
    words[t] = bvh_as_u32(bvh_as_f32(words[t]) + 1e-3f);
    expect_violation(words, "differs from scene triangle");
}

TEST_F(Corruption, TriangleIdNotIdentity) {
    auto words = m_image.words;
    words[first_triangle_word() + BVH_TRIANGLE_ID_WORD] = 0;
    expect_violation(words, "ID dword");
}

TEST_F(Corruption, EmptySlotWithABox) {
    scene::Scene single = scene::load_scene("single_triangle");
    BvhImage image = build_bvh(single).image;
    image.words[BVH_BOX32_BOUNDS_WORD + 6 * 2] = 0;
    const ValidationReport report = validate_node_image(image.words, image.emissive);
    ASSERT_FALSE(report.ok());
    EXPECT_NE(report.violations[0].message.find("non-NaN"), std::string::npos) << report.summary();
}

TEST_F(Corruption, TruncatedImage) {
    auto words = m_image.words;
    words.resize(words.size() - 16);
    expect_violation(words, "outside the image");
    EXPECT_FALSE(validate_node_image(std::vector<std::uint32_t>(8, 0), m_image.emissive).ok());
}

TEST_F(Corruption, CheckNodeImageThrowsTheFirstViolation) {
    BvhImage broken = m_image;
    broken.words[BVH_BOX32_EMISSIVE_MASK_WORD] ^= 1u;
    EXPECT_THROW(check_node_image(broken, &m_scene), std::runtime_error);
    EXPECT_NO_THROW(check_node_image(m_image, &m_scene));
}

}  // namespace
}  // namespace bvhsim::bvh
