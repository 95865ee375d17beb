// The registered shadow filters (raster/shadow/filters/), each judged by the
// same checks, so a filter added later is tested without a line here: its
// declaration is complete, its settings are read and refused as declared,
// and it renders a bounded shadow. Small scenes (96²) keep it quick on
// llvmpipe; bounds say why and what was measured when written.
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

// A filter other than `f` of the same map kind, or of the other kind when it is the only one.
const ShadowFilterType& other_than(const ShadowFilterType& f) {
  for (const ShadowFilterType& g : shadow_filters())
    if (&g != &f && g.moments() == f.moments()) return g;
  return f.moments() ? shadow_filter("hard") : shadow_filter("vsm");
}

TEST(ShadowFilterRegistry, DeclarationsAreComplete) {
  std::set<std::string> names;
  for (const ShadowFilterType& f : shadow_filters()) {
    SCOPED_TRACE(f.name);
    EXPECT_TRUE(names.insert(f.name).second) << "registered twice";
    EXPECT_EQ(find_shadow_filter(f.name), &f);
    EXPECT_FALSE(f.summary.empty());
    ASSERT_FALSE(f.glsl.empty());
    for (std::string_view part : f.glsl) EXPECT_FALSE(part.empty());
    EXPECT_NE(f.glsl.back().find("shadow_filter("), std::string_view::npos) << "its last part defines the lookup";
    EXPECT_EQ(f.glsl.back().find("shadow_filter_moments(") != std::string_view::npos, f.moments());
    EXPECT_EQ(!f.moment_formats.empty(), f.moments());
    EXPECT_EQ(f.far_moments != nullptr, f.moments());
    for (const FilterSetting& s : f.settings) {
      EXPECT_EQ(s.spec.key.rfind("shadow.", 0), 0u) << s.spec.key;
      EXPECT_FALSE(s.spec.doc.empty()) << s.spec.key;
      EXPECT_FALSE(s.uniform.empty()) << s.spec.key;
      Settings none;
      EXPECT_EQ(read_setting(none, s.spec), s.spec.fallback) << s.spec.key << ": its default passes its own check";
    }
  }
  EXPECT_EQ(find_shadow_filter("blur"), nullptr);
}

// Each filter's settings: read with it (the default, or a preset's), out of
// range refused naming the setting and the range, and refused with another
// filter naming the filters that read it.
TEST(ShadowFilterRegistry, SettingsAreReadAndRefusedAsDeclared) {
  for (const ShadowFilterType& f : shadow_filters()) {
    SCOPED_TRACE(f.name);
    Settings chosen;
    chosen.set("shadow.filter", f.name);
    const ShadowOptions o = ShadowOptions::read(chosen);
    EXPECT_EQ(o.filter, &f);
    EXPECT_NE(o.to_string().find("filter " + f.name), std::string::npos) << o.to_string();
    for (const FilterSetting& s : f.settings) {
      SCOPED_TRACE(s.spec.key);
      EXPECT_EQ(o.filter_values.at(s.spec.key), s.spec.fallback);
      if (std::isfinite(s.spec.hi)) {
        const std::string too_big = error_of({{"shadow.filter", f.name}, {s.spec.key, s.spec.hi + 1.0}});
        EXPECT_NE(too_big.find("--set " + s.spec.key + "="), std::string::npos) << too_big;
        EXPECT_NE(too_big.find("must be " + accepted_range(s.spec)), std::string::npos) << too_big;
      }
      const std::string elsewhere = error_of({{"shadow.filter", other_than(f).name}, {s.spec.key, s.spec.fallback}});
      EXPECT_NE(elsewhere.find("only applies with shadow.filter=" + filters_reading(s.spec.key)), std::string::npos)
          << elsewhere;
    }
  }
  const std::string unknown = error_of({{"shadow.filter", "blur"}});
  for (const ShadowFilterType& f : shadow_filters()) EXPECT_NE(unknown.find(f.name), std::string::npos) << unknown;
}

// Every filter shadows the ground under a box lit by a sun: values in [0, 1],
// an umbra (more than 40 ground pixels below 0.1; measured 95 to 98 of 4836
// for the seven filters at their defaults with a 512² map) and no acne
// (more than 90 % of the ground above 0.95; measured 96.1 % for poisson,
// 97.8 to 98.0 % for the others).
TEST(ShadowFilterRegistry, EveryFilterRendersABoundedShadow) {
  const Scene scene = test::box_over_plane(test::directional("sun", {1.0f, -1.0f, 0.2f}, glm::vec3(3.0f)), 96);
  for (const ShadowFilterType& f : shadow_filters()) {
    SCOPED_TRACE(f.name);
    const RenderResult r = test::render_raster(scene, {{"shadow.filter", f.name}, {"shadow.resolution", 512}});
    const Image& image = r.image;
    const test::GroundShadow g = test::ground_shadow(image);
    EXPECT_EQ(g.outside, 0);
    EXPECT_GT(g.umbra, 40);
    EXPECT_GT(g.lit, g.ground * 9 / 10);
    EXPECT_NE(image.metadata.at("raster.shadow").find("filter " + f.name), std::string::npos);
  }
}

}  // namespace
}  // namespace duo::raster
