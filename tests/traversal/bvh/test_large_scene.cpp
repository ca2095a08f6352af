// The large built-in scene ("city", about 10 M triangles): generated, built, validated, and
// built the same on 1 and 2 threads. CTest label "large" (tens of seconds).
#include <gtest/gtest.h>

#include "bvh/build_bvh.h"
#include "bvh/bvh_validator.h"
#include "scene/builtin_scenes.h"
#include "scene/scene_source.h"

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

}  // namespace
}  // namespace bvhsim::bvh
