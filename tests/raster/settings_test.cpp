// The rasterizer's settings and input checks: bad values are InputErrors,
// and every setting it knows is marked as read.
#include <gtest/gtest.h>

#include "common/util/error.h"
#include "raster/raster_renderer.h"
#include "raster/shadow/shadow_options.h"
#include "tests/support/scene_builders.h"
#include "test_scenes.h"

namespace duo::raster {
namespace {

// Not "p" + std::to_string(i): GCC 12 warns falsely (-Wrestrict) on that inlined concatenation.
std::string numbered(std::string prefix, int i) { return prefix.append(std::to_string(i)); }

Scene small_scene() {
  return test::box_over_plane(test::directional("sun", {0.3f, -1.0f, 0.2f}, glm::vec3(1.0f)), 16);
}

TEST(RasterSettings, DefaultsWhenNothingIsSet) {
  Settings settings;
  const ShadowOptions o = ShadowOptions::read(settings);
  EXPECT_EQ(o.resolution, 2048);
  EXPECT_EQ(o.polygon_offset_factor, 2.0f);
  EXPECT_EQ(o.polygon_offset_units, 4.0f);
  EXPECT_EQ(o.to_string(),
            "filter hard, bias slope (polygon offset factor 2 units 4), unorm24 standard z, cull none, resolution 2048");
}

TEST(RasterSettings, ValuesAreReadAndMarkedUsed) {
  Settings settings;
  settings.set("shadow.resolution", 512);
  settings.set("shadow.polygon_offset_factor", 1.5);
  settings.set("shadow.polygon_offset_units", 0);
  const RenderResult r = render(small_scene(), settings);
  EXPECT_NO_THROW(settings.require_all_used());
  EXPECT_EQ(r.image.metadata.at("raster.shadow"),
            "filter hard, bias slope (polygon offset factor 1.5 units 0), unorm24 standard z, cull none, resolution 512");
}

TEST(RasterSettings, ShadowSettingsAreReadEvenWithoutLights) {
  // A setting the scene gives no use for is still the renderer's, not a typo.
  Scene scene = small_scene();
  scene.lights.clear();
  Settings settings;
  settings.set("shadow.resolution", 1024);
  render(scene, settings);
  EXPECT_NO_THROW(settings.require_all_used());
}

TEST(RasterSettings, UnknownKeyIsRejectedBeforeRendering) {
  Settings settings;
  settings.set("shadow.resolutoin", 1024);
  try {
    render(small_scene(), settings);
    FAIL() << "a misspelt key should be reported";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shadow.resolutoin"), std::string::npos) << e.what();
  }
}

TEST(RasterSettings, BadResolutionIsInputError) {
  for (const nlohmann::json& value : {nlohmann::json(1000), nlohmann::json(64), nlohmann::json(16384),
                                      nlohmann::json(2048.5), nlohmann::json(0), nlohmann::json(-2048),
                                      nlohmann::json("big")}) {
    Settings settings;
    settings.set("shadow.resolution", value);
    try {
      render(small_scene(), settings);
      FAIL() << "shadow.resolution=" << value.dump() << " should be rejected";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("shadow.resolution"), std::string::npos) << e.what();
    }
  }
}

TEST(RasterSettings, BadIblSettingsAreInputErrorsNamingTheKey) {
  // The ibl.* settings are read for every frame (a scene without
  // metallic-roughness materials runs no ibl pass, but a bad value is still
  // a mistake), and another technique's setting is an unused key.
  const std::vector<std::pair<std::string, nlohmann::json>> bad = {
      {"ibl.size", 48}, {"ibl.size", 4}, {"ibl.size", 512}, {"ibl.technique", "prefiltered"}, {"ibl.multiscatter", 2}};
  for (const auto& [key, value] : bad) {
    Settings settings;
    settings.set(key, value);
    try {
      render(small_scene(), settings);
      FAIL() << key << "=" << value.dump() << " should be rejected";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  Settings settings;
  settings.set("ibl.technique", "mean");
  settings.set("ibl.size", 32);  // split_sum's
  EXPECT_THROW(render(small_scene(), settings), InputError);
}

TEST(RasterSettings, NonNumericOffsetIsInputError) {
  Settings settings;
  settings.set("shadow.polygon_offset_factor", "steep");
  EXPECT_THROW(render(small_scene(), settings), InputError);
}

TEST(RasterInput, MoreLightsThanTheShaderTakesIsInputError) {
  Scene scene = small_scene();
  for (int i = 1; i < 9; ++i)
    scene.lights.push_back(test::point(numbered("p", i), {0, 5, float(i)}, glm::vec3(1.0f)));
  ASSERT_EQ(scene.lights.size(), 9u);
  Settings settings;
  try {
    render(scene, settings);
    FAIL() << "9 lights should be rejected";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 8"), std::string::npos) << e.what();
  }
}

TEST(RasterInput, EightLightsRender) {
  Scene scene = small_scene();
  for (int i = 1; i < 8; ++i)
    scene.lights.push_back(test::point(numbered("p", i), {0, 5, float(i)}, glm::vec3(1.0f)));
  Settings settings;
  const RenderResult r = render(scene, settings);
  EXPECT_TRUE(r.image.has_channel("visibility.p7"));
}

TEST(RasterInput, DuplicateLightNamesAreInputError) {
  Scene scene = small_scene();
  scene.lights.push_back(scene.lights[0]);
  Settings settings;
  EXPECT_THROW(render(scene, settings), InputError);
}

TEST(RasterInput, MaterialOutOfRangeIsInputError) {
  Scene scene = small_scene();
  scene.meshes[1].material = 7;
  Settings settings;
  EXPECT_THROW(render(scene, settings), InputError);
}

}  // namespace
}  // namespace duo::raster
