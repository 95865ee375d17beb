// The ray tracer's settings listing (raytrace::setting_groups, what
// `duorender settings` prints) is complete: every key each integrator's
// render reads is declared there.
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "common/scene/scene_loader.h"
#include "raytrace/integrators/integrator.h"
#include "raytrace/raytrace_renderer.h"

namespace duo::raytrace {
namespace {

TEST(RaytraceSettingsListing, EveryKeyARenderReadsIsListed) {
  Scene scene = load_scene(std::string(DUO_SCENES_DIR) + "/cornell-box.json");
  scene.camera.width = scene.camera.height = 8;
  int asked = 0;
  for (const std::string& integrator : integrator_names()) {
    std::set<std::string> listed;
    for (const SettingGroup& g : setting_groups(integrator))
      for (const SettingSpec& s : g.settings) listed.insert(s.key);
    Settings settings;
    settings.set("spp", 1);
    render(scene, settings, {.integrator = integrator, .progress = false});
    for (const std::string& key : settings.asked()) {
      EXPECT_EQ(listed.count(key), 1u) << integrator << " reads " << key << " but does not list it";
      ++asked;
    }
    EXPECT_EQ(listed.count("spp"), 1u) << integrator;
  }
  EXPECT_GT(asked, 10);
}

}  // namespace
}  // namespace duo::raytrace
