// Baked AO (ao.technique=baked, raster/ao/baked_ao.h) on the rasterizer alone:
// its settings, its direction sets, exact results where the answer is known,
// and its passes in the frame's timing. The comparison with the ray tracer is
// tests/comparison/baked_ao_test.cpp.
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "common/scene/shapes.h"
#include "raster/ao/baked_ao_directions.h"
#include "raster/raster_renderer.h"
#include "tests/support/scene_builders.h"

namespace duo::raster {
namespace {

using Pairs = std::vector<std::pair<std::string, nlohmann::json>>;

RenderResult render_with(const Scene& scene, const Pairs& pairs) {
  Settings settings;
  settings.set("ao.technique", "baked");
  for (const auto& [key, value] : pairs) settings.set(key, value);
  return render(scene, settings);
}

// A 4 × 4 floor seen from above, optionally with a unit box standing on it.
Scene floor_scene(bool box) {
  Scene scene;
  scene.camera = test::camera({0, 5, 0}, {0, 0, 0}, 48, 48, 60.0f, {0, 0, -1});
  const std::uint32_t grey = test::add_material(scene, test::diffuse(glm::vec3(0.5f)));
  test::add_mesh(scene, test::ground({0, 0, 0}, 2.0f), grey, "floor");
  if (box) test::add_mesh(scene, test::translated(make_box(glm::vec3(1.0f)), {0, 0.5f, 0}), grey, "box");
  scene.environment.radiance = glm::vec3(1.0f);
  return scene;
}

// The message of the InputError render_with throws, or "" when it does not throw.
std::string input_error(const Pairs& pairs) {
  try {
    render_with(floor_scene(false), pairs);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(BakedAoSettings, BadValuesAreInputErrorsNamingTheKey) {
  EXPECT_NE(input_error({{"ao.storage", "texture"}}).find("ao.storage"), std::string::npos);
  EXPECT_NE(input_error({{"ao.directions", 0}}).find("ao.directions"), std::string::npos);
  EXPECT_NE(input_error({{"ao.direction_set", "halton"}}).find("ao.direction_set"), std::string::npos);
  EXPECT_NE(input_error({{"ao.map_resolution", 8}}).find("ao.map_resolution"), std::string::npos);
  EXPECT_NE(input_error({{"ao.bias", -1}}).find("ao.bias"), std::string::npos);
  EXPECT_NE(input_error({{"ao.storage", "lightmap"}, {"ao.lightmap_texels_per_unit", 0}}).find("ao.lightmap_texels_per_unit"),
            std::string::npos);
  // Beyond the GL's limit (queried: 1 << 20 exceeds every GL_MAX_TEXTURE_SIZE).
  EXPECT_NE(input_error({{"ao.map_resolution", 1 << 20}}).find("ao.map_resolution"), std::string::npos);
  // A depth map cannot honour a radius (raster/ao/baked_ao_options.h): refused, with the reason.
  EXPECT_NE(input_error({{"ao.radius", 0.5}}).find("ao.radius"), std::string::npos);
  // Another technique's setting, or a lightmap setting with vertex storage, is never read: named as unknown.
  EXPECT_NE(input_error({{"ao.samples", 8}}).find("ao.samples"), std::string::npos);
  EXPECT_NE(input_error({{"ao.lightmap_texels_per_unit", 8}}).find("ao.lightmap_texels_per_unit"), std::string::npos);
}

TEST(BakedAoDirections, EachSetIsUnitAndBalancedOverTheSphere) {
  // Equal-solid-angle sets: the mean direction is ~0, and the mean of |z|
  // (the cosine over the sphere) is ½. Bounds: Fibonacci's quadrature error
  // is O(1/N) (measured 1e-3 at N = 256); the stratified set's jitter adds
  // O(N^-3/4) noise (measured 0.006, 0.003): 0.02 and 0.01 hold with margin.
  for (AoDirectionSet set : {AoDirectionSet::Fibonacci, AoDirectionSet::Stratified}) {
    const std::vector<glm::vec3> d = bake_directions(set, 256);
    ASSERT_EQ(d.size(), 256u);
    glm::dvec3 mean(0.0);
    double abs_z = 0.0;
    for (glm::vec3 v : d) {
      EXPECT_NEAR(glm::length(v), 1.0f, 1e-6f);
      mean += glm::dvec3(v) / 256.0;
      abs_z += std::abs(v.z) / 256.0;
    }
    EXPECT_LT(glm::length(mean), 0.02) << int(set);
    EXPECT_NEAR(abs_z, 0.5, 0.01) << int(set);
  }
  // Counts that do not fill a grid still give exactly N directions.
  EXPECT_EQ(bake_directions(AoDirectionSet::Stratified, 37).size(), 37u);
}

TEST(BakedAo, OpenFloorIsExactlyUnoccludedInBothStorages) {
  // Nothing above a lone plane: every direction above the horizon is free, so
  // the normalised sum is exactly 1 (no quadrature error), at every pixel.
  for (const char* storage : {"vertex", "lightmap"}) {
    const RenderResult r = render_with(floor_scene(false), {{"ao.storage", storage}, {"ao.directions", 32}});
    const int ao = r.image.channel("ao");
    for (int y = 0; y < r.image.height(); ++y)
      for (int x = 0; x < r.image.width(); ++x) ASSERT_EQ(r.image.at(x, y, ao), 1.0f) << storage << " " << x << "," << y;
  }
}

TEST(BakedAo, BoxDarkensTheFloorAroundItAndThePassesAreTimedApart) {
  const RenderResult r = render_with(floor_scene(true), {{"ao.storage", "lightmap"}, {"ao.directions", 64}});
  const int ao = r.image.channel("ao");
  // The view is 5.77 units across at the floor (48 px): pixel (29, 24) is the
  // floor at x = 0.66, 0.16 from the box's side, which hides over a third of
  // its cosine-weighted hemisphere; pixel (39, 39) is the floor at
  // (1.86, 1.86), which sees the box only low over its horizon. Measured
  // 0.62 and 0.994 (the comparison tests bound the baker against the ray
  // tracer); the bounds only say that occlusion is there, and not far away.
  const float foot = r.image.at(29, 24, ao), corner = r.image.at(39, 39, ao);
  EXPECT_LT(foot, 0.7f);
  EXPECT_GT(corner, 0.95f);
  std::set<std::string> names;
  for (const PassTime& p : r.passes) names.insert(p.name);
  for (const char* pass : {"ao_bake_setup", "ao_bake", "ao_bake_dilate", "ao_apply", "lighting"})
    EXPECT_TRUE(names.count(pass)) << pass;
}

}  // namespace
}  // namespace duo::raster
