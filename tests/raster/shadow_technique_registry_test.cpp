// The registered shadow techniques (raster/shadow/techniques/), each judged
// by the same checks, so a technique added later is tested without a line
// here: its declaration is complete, it is chosen by its name, a technique
// without maps refuses every map setting, and it renders a bounded shadow.
#include <algorithm>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "common/util/error.h"
#include "raster/raster_renderer.h"
#include "raster/shadow/shadow_options.h"
#include "tests/support/scene_builders.h"
#include "test_scenes.h"

namespace duo::raster {
namespace {

std::string error_of(const test::SettingList& list) { return test::shadow_options_error(list); }

const ShadowTechniqueType* chosen(const test::SettingList& list) {
  Settings settings;
  for (const auto& [key, value] : list) settings.set(key, value);
  return ShadowOptions::read(settings).technique;
}

TEST(ShadowTechniqueRegistry, DeclarationsAreComplete) {
  std::set<std::string> names;
  ASSERT_FALSE(shadow_techniques().empty());
  EXPECT_EQ(shadow_techniques().front().name, "shadow_map") << "the first is the default";
  EXPECT_EQ(ShadowOptions{}.technique, &shadow_techniques().front());
  for (const ShadowTechniqueType& t : shadow_techniques()) {
    SCOPED_TRACE(t.name);
    EXPECT_TRUE(names.insert(t.name).second) << "registered twice";
    EXPECT_EQ(find_shadow_technique(t.name), &t);
    EXPECT_FALSE(t.summary.empty());
    ASSERT_NE(t.settings, nullptr);
    EXPECT_NE(t.read, nullptr);
    EXPECT_NE(t.describe, nullptr);
    EXPECT_NE(t.render, nullptr);
    for (const SettingSpec& s : t.settings()) {
      EXPECT_EQ(s.key.rfind("shadow.", 0), 0u) << s.key;
      EXPECT_FALSE(s.doc.empty()) << s.key;
      Settings none;
      if (s.type != SettingSpec::Type::Custom) {
        EXPECT_EQ(read_setting(none, s), s.fallback) << s.key << ": its default passes its own check";
      }
    }
  }
  EXPECT_EQ(find_shadow_technique("stencil"), nullptr);
  const std::string unknown = error_of({{"shadow.technique", "stencil"}});
  for (const ShadowTechniqueType& t : shadow_techniques()) EXPECT_NE(unknown.find(t.name), std::string::npos) << unknown;
}

TEST(ShadowTechniqueRegistry, EachIsChosenByItsNameAndDescribesItself) {
  for (const ShadowTechniqueType& t : shadow_techniques()) {
    SCOPED_TRACE(t.name);
    Settings settings;
    settings.set("shadow.technique", t.name);
    const ShadowOptions o = ShadowOptions::read(settings);
    EXPECT_EQ(o.technique, &t);
    EXPECT_EQ(o.to_string(), t.describe(o));
    EXPECT_NO_THROW(settings.require_all_used());
  }
}

// shadow.cascades > 1 chose cascades before the technique had a name, and still does.
TEST(ShadowTechniqueRegistry, CascadesAreChosenByTheirCountOrAPreset) {
  const ShadowTechniqueType* cascades = &shadow_technique("cascades");
  const ShadowTechniqueType* map = &shadow_technique("shadow_map");
  EXPECT_EQ(chosen({}), map);
  EXPECT_EQ(chosen({{"shadow.cascades", 1}}), map);
  EXPECT_EQ(chosen({{"shadow.cascades", 3}}), cascades);
  EXPECT_EQ(chosen({{"shadow.technique", "shadow_map"}, {"shadow.cascades", 2}}), cascades);
  EXPECT_EQ(chosen({{"shadow.preset", "godot"}}), cascades) << "Godot's preset has 4 cascades";
  Settings named;
  named.set("shadow.technique", "cascades");
  EXPECT_EQ(ShadowOptions::read(named).cascades.count, 4) << "named without a count: the most cascades";
  const std::string one = error_of({{"shadow.technique", "cascades"}, {"shadow.cascades", 1}});
  EXPECT_NE(one.find("contradicts --set shadow.technique=cascades: it needs 2 to 4"), std::string::npos) << one;
  const std::string moments = error_of({{"shadow.technique", "cascades"}, {"shadow.filter", "vsm"}});
  EXPECT_NE(moments.find("cascaded moment maps are not implemented"), std::string::npos) << moments;
}

// A technique without maps refuses every setting of the techniques with
// maps and of every filter; its own settings are refused with the others.
TEST(ShadowTechniqueRegistry, ATechniqueWithoutMapsRefusesEveryMapSetting) {
  int checked = 0;
  for (const ShadowTechniqueType& t : shadow_techniques()) {
    if (t.renders_maps) continue;
    SCOPED_TRACE(t.name);
    for (const ShadowTechniqueType& other : shadow_techniques()) {
      if (!other.renders_maps) continue;
      for (const SettingSpec& s : other.settings()) {
        const std::string e = error_of({{"shadow.technique", t.name}, {s.key, s.fallback}});
        EXPECT_NE(e.find("--set " + s.key + " contradicts --set shadow.technique=" + t.name), std::string::npos) << e;
        ++checked;
      }
      for (const SettingSpec& s : t.settings()) {
        const std::string e = error_of({{"shadow.technique", other.name}, {s.key, s.fallback}});
        EXPECT_NE(e.find("--set " + s.key + ": only applies with shadow.technique=" + t.name), std::string::npos)
            << e;
      }
    }
    for (const ShadowFilterType& f : shadow_filters())
      for (const FilterSetting& s : f.settings) {
        const std::string e = error_of({{"shadow.technique", t.name}, {s.spec.key, s.spec.fallback}});
        EXPECT_NE(e.find("contradicts --set shadow.technique=" + t.name), std::string::npos) << e;
      }
  }
  EXPECT_GT(checked, 15) << "the maps' settings: resolution, filter, depth format, biases, cascades";
}

// Every technique shadows the ground under a box lit by a sun: an umbra
// (more than 40 ground pixels below 0.1) and no acne (more than 90 % of the
// ground above 0.95). Measured when written, with a 512² map where there is
// one: 98 umbra pixels of 4836 and 98.0 % lit for shadow_map, 100 and 97.9 %
// for cascades, 98 and 98.0 % for planar.
TEST(ShadowTechniqueRegistry, EveryTechniqueRendersABoundedShadow) {
  const Scene scene = test::box_over_plane(test::directional("sun", {1.0f, -1.0f, 0.2f}, glm::vec3(3.0f)), 96);
  for (const ShadowTechniqueType& t : shadow_techniques()) {
    SCOPED_TRACE(t.name);
    test::SettingList settings = {{"shadow.technique", t.name}};
    if (t.renders_maps) settings.emplace_back("shadow.resolution", 512);
    const Image& image = test::render_raster(scene, settings).image;
    const test::GroundShadow g = test::ground_shadow(image);
    EXPECT_EQ(g.outside, 0);
    EXPECT_GT(g.umbra, 40);
    EXPECT_GT(g.lit, g.ground * 9 / 10);
    Settings read;
    for (const auto& [key, value] : settings) read.set(key, value);
    EXPECT_EQ(image.metadata.at("raster.shadow"), ShadowOptions::read(read).to_string());
  }
}

// Naming the technique is the same frame as asking for its cascades by count.
TEST(ShadowTechniqueRegistry, NamedCascadesAreTheFrameOfTheirCount) {
  const Scene scene = test::box_over_plane(test::directional("sun", {1.0f, -1.0f, 0.2f}, glm::vec3(3.0f)), 64);
  const Image named = test::render_raster(scene, {{"shadow.technique", "cascades"}, {"shadow.resolution", 256}}).image;
  const Image counted = test::render_raster(scene, {{"shadow.cascades", 4}, {"shadow.resolution", 256}}).image;
  ASSERT_EQ(named.channels(), counted.channels());
  EXPECT_EQ(named.metadata.at("raster.shadow"), counted.metadata.at("raster.shadow"));
  EXPECT_NE(named.metadata.at("raster.shadow").find("4 cascades"), std::string::npos);
  ASSERT_EQ(named.data().size(), counted.data().size());
  EXPECT_TRUE(std::equal(named.data().begin(), named.data().end(), counted.data().begin())) << "bit for bit";
}

}  // namespace
}  // namespace duo::raster
