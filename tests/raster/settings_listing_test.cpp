// The rasterizer's settings listing (raster/raster_settings.h, what
// `duorender settings` prints) is complete: every key a render reads, in
// each technique's configuration, is declared there, so nothing --set
// accepts is missing from the listing.
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "raster/raster_renderer.h"
#include "raster/raster_settings.h"
#include "raster/shadow/filters/shadow_filter.h"
#include "tests/support/scene_builders.h"
#include "test_scenes.h"

namespace duo::raster {
namespace {

TEST(RasterSettingsListing, EveryKeyARenderReadsIsListed) {
  std::set<std::string> listed;
  for (const SettingGroup& g : setting_groups())
    for (const SettingSpec& s : g.settings) listed.insert(s.key);
  Scene scene = test::box_over_plane(test::directional("sun", {1.0f, -1.0f, 0.2f}, glm::vec3(3.0f)), 16);
  scene.materials.front().type = MaterialType::Mirror;  // so the reflection technique reads its settings
  std::vector<test::SettingList> configurations = {
      {}, {{"shadow.technique", "planar"}}, {{"shadow.cascades", 2}}, {{"shadow.bias", "constant+normal_offset"}},
      {{"ao.technique", "baked"}, {"ao.storage", "lightmap"}}, {{"ao.technique", "ssao"}}, {{"ao.technique", "gtao"}},
      {{"reflection.technique", "cube_static"}}, {{"reflection.technique", "cube_dynamic"}}, {{"msaa", 4}},
      {{"shadow.preset", "filament"}}};
  for (const ShadowFilterType& f : shadow_filters()) configurations.push_back({{"shadow.filter", f.name}});
  int asked = 0;
  for (const test::SettingList& list : configurations) {
    Settings settings;
    for (const auto& [k, v] : list) settings.set(k, v);
    render(scene, settings);
    for (const std::string& key : settings.asked()) {
      EXPECT_EQ(listed.count(key), 1u) << key << " is read but not listed (" << nlohmann::json(list).dump() << ")";
      ++asked;
    }
  }
  EXPECT_GT(asked, 100);  // the check saw the readers at work
}

}  // namespace
}  // namespace duo::raster
