// The large built-in scenes ("courtyard", about 2.2 M triangles, and "city", about 10 M):
// generated, built, validated, and built the same on 1 and 2 threads. CTest label "large"
// (tens of seconds).
#include <gtest/gtest.h>

#include "bvhsim/bvh/build_bvh.h"
#include "bvhsim/bvh/bvh_validator.h"
#include "bvhsim/scene/builtin_scenes.h"
#include "bvhsim/scene/scene_source.h"

namespace bvhsim::bvh {
namespace {

TEST(LargeScene, CityBuildsValidatesAndIsDeterministic) {
    const scene::Scene city = scene::load_scene("city");
    EXPECT_GE(city.triangle_count(), 8'000'000u);
    EXPECT_LE(city.triangle_count(), 12'000'000u);
    EXPECT_EQ(scene::scene_fingerprint(city), scene::scene_fingerprint(scene::make_city_scene()));
    BuildConfig two;
    two.threads = 2;
    const BvhBuild build = build_bvh(city, two);
    EXPECT_NO_THROW(check_node_image(build.image, &city));
    BuildConfig one;
    one.threads = 1;
    EXPECT_EQ(image_fingerprint(build_bvh(city, one).image.words),
              image_fingerprint(build.image.words));
}

TEST(LargeScene, CourtyardIsTheDefaultDenseSceneAndIsDeterministic) {
    EXPECT_EQ(scene::builtin_scenes().front().name, scene::kDefaultSceneName);
    const scene::Scene courtyard = scene::load_scene(scene::kDefaultSceneName);
    EXPECT_EQ(courtyard.name, "courtyard");
    EXPECT_NO_THROW(scene::check_scene(courtyard));
    // Its node image (about 127 B per triangle) must outgrow a 128 MB last-level cache.
    EXPECT_GE(courtyard.triangle_count(), 2'000'000u);
    EXPECT_LE(courtyard.triangle_count(), 3'000'000u);
    EXPECT_EQ(scene::scene_fingerprint(courtyard),
              scene::scene_fingerprint(scene::make_courtyard_scene()));
    std::size_t emissive = 0;
    for (std::size_t t = 0; t < courtyard.triangle_count(); ++t)
        emissive += courtyard.triangle_is_emissive(t);
    EXPECT_GT(emissive, 100u);  // lanterns and the sky panel
    int textured = 0;
    for (const scene::Material& m : courtyard.materials) textured += m.base_color_texture >= 0;
    EXPECT_GE(textured, 6);
    ASSERT_GE(courtyard.views.size(), 2u);
    EXPECT_EQ(courtyard.views.front().name, "gallery");

    BuildConfig two;
    two.threads = 2;
    const BvhBuild build = build_bvh(courtyard, two);
    EXPECT_NO_THROW(check_node_image(build.image, &courtyard));
    EXPECT_GT(build.image.bytes(), std::size_t(128) << 20);
    BuildConfig one;
    one.threads = 1;
    EXPECT_EQ(image_fingerprint(build_bvh(courtyard, one).image.words),
              image_fingerprint(build.image.words));
}

}  // namespace
}  // namespace bvhsim::bvh
