// Which depth-map textures allocate_shadow_maps creates: a 2D array for the
// directional and spot lights and a cube array for the point (and area)
// lights, and none for techniques that never read them (moment filters
// render moment maps, planar shadows masks), though the views and layers
// those techniques read are still fitted.
#include <gtest/gtest.h>

#include "common/util/settings.h"
#include "raster/passes/shadow_pass.h"
#include "raster/render_device.h"
#include "raster/shaders/raster_shared.h"
#include "tests/support/scene_builders.h"

namespace duo::raster {
namespace {

ShadowMaps allocate(const std::vector<std::pair<std::string, nlohmann::json>>& list) {
  Settings settings;
  for (const auto& [key, value] : list) settings.set(key, value);
  // Small maps; planar rejects the setting (it renders none: 2048² would have been allocated).
  if (list.front().first != "shadow.technique") settings.set("shadow.resolution", 128);
  const ShadowOptions options = ShadowOptions::read(settings);
  const std::vector<Light> lights = {test::directional("sun", {0, -1, 0.3f}, glm::vec3(1.0f)),
                                     test::point("lamp", {0, 3, 0}, glm::vec3(1.0f))};
  Bounds3 bounds;
  bounds.extend(glm::vec3(-1.0f));
  bounds.extend(glm::vec3(1.0f));
  ShadowMaps maps = allocate_shadow_maps(lights, bounds, options);
  RenderDevice::get().errors().check();
  return maps;
}

TEST(RasterShadowAllocation, DepthMapsOnlyForTheFiltersThatReadThem) {
  RenderDevice& device = RenderDevice::get();
  const RenderDevice::Session session(device);
  for (const char* filter : {"hard", "pcf", "poisson", "pcss"}) {
    SCOPED_TRACE(filter);
    const ShadowMaps maps = allocate({{"shadow.filter", filter}});
    EXPECT_NE(maps.maps_2d.get(), 0u);
    EXPECT_NE(maps.cubes.get(), 0u);
  }
  const std::vector<std::vector<std::pair<std::string, nlohmann::json>>> unread = {
      {{"shadow.filter", "vsm"}}, {{"shadow.filter", "evsm"}}, {{"shadow.technique", "planar"}}};
  for (const auto& list : unread) {
    SCOPED_TRACE(list.front().second.dump());
    const ShadowMaps maps = allocate(list);
    EXPECT_EQ(maps.maps_2d.get(), 0u);
    EXPECT_EQ(maps.cubes.get(), 0u);
    // What the moment pass and the lighting pass still read.
    ASSERT_EQ(maps.views.size(), 2u);
    EXPECT_EQ(maps.views[0].kind, shared::DUO_SHADOW_2D);
    EXPECT_EQ(maps.views[1].kind, shared::DUO_SHADOW_CUBE);
    EXPECT_EQ(maps.layers, (std::vector<int>{0, 0}));
  }
}

}  // namespace
}  // namespace duo::raster
