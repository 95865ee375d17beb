// VSM/EVSM (shadow.filter=vsm|evsm) and planar projected shadows
// (shadow.technique=planar) rendered through raster::render with the
// settings a CLI --set gives: visibility in [0, 1], soft moment edges, the
// planar technique's agreement with an exact ray cast on its receiver and its
// blindness everywhere else, and the errors for what neither supports.
// Small scenes (96²) so the suite stays quick on llvmpipe; each bound says
// why and what was measured when written (llvmpipe, Mesa 22.3.6).
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "common/scene/shapes.h"
#include "common/util/error.h"
#include "raster/raster_renderer.h"
#include "tests/support/scene_builders.h"
#include "test_scenes.h"

namespace duo::raster {
namespace {

using test::SettingList;

std::string error_of(const Scene& scene, const SettingList& list) {
  try {
    test::render_raster(scene, list);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const Light kSun = test::directional("sun", {1.0f, -1.0f, 0.2f}, glm::vec3(3.0f));

// visibility.<light> over the pixels of the receiver (object id 1, the
// ground), and whether any pixel at all lies outside [0, 1].
struct VisibilityStats {
  int outside = 0;                              // any pixel, background included
  int ground = 0, shadowed = 0, edge = 0, lit = 0;  // ground pixels: v < 0.1, 0.05 < v < 0.95, v > 0.95
};

VisibilityStats stats(const Image& image, const std::string& light) {
  const int c = image.channel("visibility." + light), id = image.channel("objectid");
  VisibilityStats s;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const float v = image.at(x, y, c);
      s.outside += !(v >= 0.0f && v <= 1.0f);
      if (image.at(x, y, id) != 1.0f) continue;
      ++s.ground;
      s.shadowed += v < 0.1f;
      s.edge += v > 0.05f && v < 0.95f;
      s.lit += v > 0.95f;
    }
  return s;
}

// Both moment filters render the box's shadow on the ground: every value in
// [0, 1], an umbra, and a soft edge that widens with the blur, where the hard
// filter has none (aa 1: its visibility is 0 or 1). At 96² with a 512² map a
// texel is ~0.15 pixel, so the default 5-texel blur gives a thin edge
// (measured 14 edge pixels, vsm and evsm alike; 97 shadowed of 4836 ground
// pixels) and a 31-texel one a wide one (measured vsm 88, evsm 90): bounds
// are "some" and "at least twice as many".
TEST(RasterMomentFilters, RenderSoftBoundedShadows) {
  const Scene scene = test::box_over_plane(kSun, 96);
  const VisibilityStats hard = stats(test::render_raster(scene, {{"shadow.resolution", 512}}).image, "sun");
  EXPECT_EQ(hard.edge, 0);
  for (const char* filter : {"vsm", "evsm"}) {
    SCOPED_TRACE(filter);
    const RenderResult r = test::render_raster(scene, {{"shadow.filter", filter}, {"shadow.resolution", 512}});
    const VisibilityStats s = stats(r.image, "sun");
    const VisibilityStats wide =
        stats(test::render_raster(scene, {{"shadow.filter", filter}, {"shadow.resolution", 512}, {"shadow.vsm_blur", 31}}).image,
              "sun");
    EXPECT_EQ(s.outside, 0);
    EXPECT_EQ(wide.outside, 0);
    EXPECT_GT(s.shadowed, 40);             // the umbra (hard: measured 97)
    EXPECT_GT(s.lit, s.ground * 9 / 10);  // no acne: the lit ground stays lit without any bias
    EXPECT_GT(s.edge, 0);
    EXPECT_GE(wide.edge, 2 * s.edge);
    EXPECT_NE(r.image.metadata.at("raster.shadow").find(std::string(filter) + " "), std::string::npos);
    bool moments_pass = false, blur_pass = false, shadow_pass = false;
    for (const auto& pass : r.passes) {
      moments_pass |= pass.name == "moments.sun";
      blur_pass |= pass.name == "moments_blur.sun";
      shadow_pass |= pass.name == "shadow.sun";
    }
    EXPECT_TRUE(moments_pass);
    EXPECT_TRUE(blur_pass);
    EXPECT_FALSE(shadow_pass);  // the depth map is not rendered for moment filters
  }
}

// Mipmapped moments (explicit LOD in the lighting pass) stay in [0, 1] and
// still shadow the umbra (measured 91 ground pixels below 0.1 at 96², 97
// without mipmaps).
TEST(RasterMomentFilters, MipmapsRender) {
  const Scene scene = test::box_over_plane(kSun, 96);
  const RenderResult r =
      test::render_raster(scene, {{"shadow.filter", "vsm"}, {"shadow.resolution", 512}, {"shadow.vsm_mipmaps", true}});
  const VisibilityStats s = stats(r.image, "sun");
  EXPECT_EQ(s.outside, 0);
  EXPECT_GT(s.shadowed, 40);
}

TEST(RasterMomentFilters, PointLightsAndDepthMapSettingsAreErrors) {
  const Scene bulb = test::box_over_plane(test::point("bulb", {-2.5f, 5.0f, 0.3f}, glm::vec3(50.0f)), 32);
  for (const char* filter : {"vsm", "evsm"}) {
    const std::string point = error_of(bulb, {{"shadow.filter", filter}});
    EXPECT_NE(point.find("point lights are not supported"), std::string::npos) << point;
    EXPECT_NE(point.find("bulb"), std::string::npos) << point;
    const Scene sun = test::box_over_plane(kSun, 32);
    const std::string contradiction = error_of(sun, {{"shadow.filter", filter}, {"shadow.reversed_z", true}});
    EXPECT_NE(contradiction.find("shadow.reversed_z"), std::string::npos) << contradiction;
    EXPECT_NE(contradiction.find(std::string("shadow.filter=") + filter), std::string::npos) << contradiction;
  }
}

// box_over_plane with a second, small box floating over the first: it
// shadows the big box's top face, which a planar shadow (ground only) cannot.
Scene two_boxes(int size) {
  Scene scene = test::box_over_plane(kSun, size);
  test::add_mesh(scene, test::translated(make_box(glm::vec3(0.5f)), {-0.9f, 3.2f, 0.0f}), 0, "small box");
  return scene;
}

// Per pixel against the exact ray cast (tests/raster/test_scenes.h), split
// by whether the pixel shows the receiver (object id 1, the ground).
struct PlanarAgreement {
  int ground = 0, ground_wrong = 0;        // ground pixels; those whose visibility differs from the ray cast
  int casters_shadowed = 0, casters_leak = 0;  // caster pixels facing the light the ray cast shadows; lit by planar
  int casters_darkened = 0;                // caster pixels facing the light that planar shadows at all
};

PlanarAgreement planar_agreement(const Scene& scene, const Image& image) {
  PlanarAgreement a;
  const int id = image.channel("objectid"), vis = image.channel("visibility.sun");
  const int nx = image.channel("normal.X"), ny = image.channel("normal.Y"), nz = image.channel("normal.Z");
  const glm::vec3 wi = -glm::normalize(kSun.direction);
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const auto p = test::pixel_position(scene, image, x, y);
      if (!p) continue;
      const glm::vec3 n(image.at(x, y, nx), image.at(x, y, ny), image.at(x, y, nz));
      if (glm::dot(n, wi) <= 0.05f) continue;  // faces away: both say 0 without a lookup
      const float reference = test::ray_cast_visibility(scene, kSun, *p, n);
      const float v = image.at(x, y, vis);
      if (image.at(x, y, id) == 1.0f) {
        ++a.ground;
        a.ground_wrong += (v > 0.5f) != (reference > 0.5f);
      } else {
        a.casters_darkened += v < 1.0f;
        if (reference < 0.5f) {
          ++a.casters_shadowed;
          a.casters_leak += v > 0.5f;
        }
      }
    }
  return a;
}

// On its receiver the planar shadow is the exact hard shadow: no map, so
// only outline pixels could differ (measured 0 of 4816 ground pixels at 96²;
// bound 1 % for rasterisation rounding on other drivers); the small box's
// shadow on the big box's top is missed entirely (measured 28 of 28 shadowed
// caster pixels lit), and no caster pixel is ever darkened.
TEST(RasterPlanarShadows, ExactOnTheReceiverBlindElsewhere) {
  const Scene scene = two_boxes(96);
  const RenderResult r = test::render_raster(scene, {{"shadow.technique", "planar"}});
  EXPECT_EQ(stats(r.image, "sun").outside, 0);
  const PlanarAgreement a = planar_agreement(scene, r.image);
  ASSERT_GT(a.ground, 4000);
  EXPECT_LT(a.ground_wrong, a.ground / 100) << a.ground_wrong << " of " << a.ground;
  ASSERT_GT(a.casters_shadowed, 20);
  EXPECT_EQ(a.casters_leak, a.casters_shadowed);
  EXPECT_EQ(a.casters_darkened, 0);
  EXPECT_NE(r.image.metadata.at("raster.shadow").find("planar"), std::string::npos);
}

// A caster entirely below the receiver's plane, and a light under the plane,
// do not project: the ground stays lit (visibility 1 on every lit ground pixel).
TEST(RasterPlanarShadows, CastersBelowThePlaneDoNotProject) {
  Scene scene = test::box_over_plane(kSun, 64);
  scene.meshes[1] = test::translated(make_box(glm::vec3(1.0f)), {0.0f, -3.0f, 0.0f});
  scene.meshes[1].name = "box";
  scene.meshes[1].object_id = 2;
  const RenderResult r = test::render_raster(scene, {{"shadow.technique", "planar"}});
  const int id = r.image.channel("objectid"), vis = r.image.channel("visibility.sun");
  int ground = 0, shadowed = 0;
  for (int y = 0; y < r.image.height(); ++y)
    for (int x = 0; x < r.image.width(); ++x)
      if (r.image.at(x, y, id) == 1.0f) {
        ++ground;
        shadowed += r.image.at(x, y, vis) < 1.0f;
      }
  ASSERT_GT(ground, 1000);
  EXPECT_EQ(shadowed, 0);
}

TEST(RasterPlanarShadows, BadReceiversAndShadowMapSettingsAreErrors) {
  const Scene scene = test::box_over_plane(kSun, 32);
  std::string e = error_of(scene, {{"shadow.technique", "planar"}, {"shadow.planar_receiver", "box"}});
  EXPECT_NE(e.find("not planar"), std::string::npos) << e;
  e = error_of(scene, {{"shadow.technique", "planar"}, {"shadow.planar_receiver", "nothing"}});
  EXPECT_NE(e.find("no shape or mesh called 'nothing'"), std::string::npos) << e;
  e = error_of(scene, {{"shadow.technique", "planar"}, {"shadow.filter", "pcf"}});
  EXPECT_NE(e.find("shadow.filter contradicts --set shadow.technique=planar"), std::string::npos) << e;
  e = error_of(scene, {{"shadow.planar_receiver", "ground"}});
  EXPECT_NE(e.find("shadow.technique=planar"), std::string::npos) << e;
  Scene boxes_only = scene;
  boxes_only.meshes.erase(boxes_only.meshes.begin());
  boxes_only.meshes[0].object_id = 1;
  e = error_of(boxes_only, {{"shadow.technique", "planar"}});
  EXPECT_NE(e.find("no planar mesh"), std::string::npos) << e;
}

}  // namespace
}  // namespace duo::raster
