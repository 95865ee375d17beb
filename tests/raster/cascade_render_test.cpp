// Cascaded shadow maps rendered (raster/shadow/cascades.h wired into the
// shadow and lighting passes): the settings' errors, the cascade.<light>
// debug channel along the image's centre column, the shadow boundary near
// the camera against an exact CPU ray cast, and shadow.cascades=1 bit for
// bit the default frame. Bounds were measured on llvmpipe (Mesa 22.3.6).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "common/scene/camera.h"
#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "raster/raster_renderer.h"
#include "raster/shadow/cascades.h"
#include "tests/support/scene_builders.h"
#include "tests/support/test_output.h"
#include "test_scenes.h"

namespace duo::raster {
namespace {

using test::SettingList;

Scene grazing(int size) {
  Scene scene = load_scene(std::filesystem::path(DUO_SOURCE_DIR) / "scenes/acne-grazing.json");
  scene.camera.width = size;
  scene.camera.height = size;
  return scene;
}

TEST(RasterCascades, SettingsAreCheckedBeforeRendering) {
  const Scene scene = test::box_over_plane(test::directional("sun", {1.0f, -1.0f, 0.2f}, glm::vec3(3.0f)), 32);
  // Each is an InputError (exit 2), not a silently ignored key.
  EXPECT_THROW(test::render_raster(scene, {{"shadow.cascades", 5}}), InputError);
  EXPECT_THROW(test::render_raster(scene, {{"shadow.cascades", 0}}), InputError);
  EXPECT_THROW(test::render_raster(scene, {{"shadow.cascades", 2.5}}), InputError);
  EXPECT_THROW(test::render_raster(scene, {{"shadow.cascades", 2}, {"shadow.cascade_fit", "disc"}}), InputError);
  EXPECT_THROW(test::render_raster(scene, {{"shadow.cascades", 2}, {"shadow.cascade_blend", 0.7}}), InputError);
  EXPECT_THROW(test::render_raster(scene, {{"shadow.cascades", 2}, {"shadow.filter", "vsm"}}), InputError);
  EXPECT_THROW(test::render_raster(scene, {{"shadow.cascades", 2}, {"shadow.technique", "planar"}}), InputError);
  // Accepted: the report names the cascades, one timed shadow pass per cascade, and the debug channel exists.
  const RenderResult r = test::render_raster(scene, {{"shadow.cascades", 3}, {"shadow.cascade_fit", "box"}});
  EXPECT_NE(r.image.metadata.at("raster.shadow").find("3 cascades"), std::string::npos)
      << r.image.metadata.at("raster.shadow");
  std::vector<std::string> names;
  for (const auto& p : r.passes) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"gbuffer", "shadow.sun.c0", "shadow.sun.c1", "shadow.sun.c2",
                                             "lighting_setup", "lighting", "readback"}));
  EXPECT_TRUE(r.image.has_channel("cascade.sun"));
  // Supersampled, the channel is the mean of each pixel's samples: still within [0, count) on the lit scene.
  const RenderResult ss = test::render_raster(scene, {{"shadow.cascades", 2}, {"aa", 2}});
  const int sc = ss.image.channel("cascade.sun");
  float lo = 10.0f, hi = -10.0f;
  for (int y = 0; y < ss.image.height(); ++y)
    for (int x = 0; x < ss.image.width(); ++x) {
      lo = std::min(lo, ss.image.at(x, y, sc));
      hi = std::max(hi, ss.image.at(x, y, sc));
    }
  EXPECT_GE(lo, -1.0f);  // −1: background (the ground does not reach the corners)
  EXPECT_LT(hi, 2.0f);
  EXPECT_GE(ss.image.at(16, 16, sc), 0.0f);  // the box top at the centre reads a cascade
  // A point light has no cascades: its channel is −1 everywhere.
  const Scene bulb = test::box_over_plane(test::point("bulb", {-2.5f, 5.0f, 0.3f}, glm::vec3(50.0f)), 32);
  const RenderResult p = test::render_raster(bulb, {{"shadow.cascades", 4}});
  const int c = p.image.channel("cascade.bulb");
  for (int y = 0; y < p.image.height(); ++y)
    for (int x = 0; x < p.image.width(); ++x) ASSERT_EQ(p.image.at(x, y, c), -1.0f) << x << "," << y;
}

// shadow.cascades=1 is the frame without the setting, bit for bit, and adds no channel.
TEST(RasterCascades, OneCascadeIsTheDefaultFrame) {
  const Scene scene = grazing(96);
  const RenderResult plain = test::render_raster(scene, {});
  const RenderResult one = test::render_raster(scene, {{"shadow.cascades", 1}});
  ASSERT_EQ(plain.image.channel_count(), one.image.channel_count());
  EXPECT_FALSE(one.image.has_channel("cascade.sun"));
  int differing = 0;
  for (int y = 0; y < plain.image.height(); ++y)
    for (int x = 0; x < plain.image.width(); ++x)
      for (int c = 0; c < plain.image.channel_count(); ++c) differing += plain.image.at(x, y, c) != one.image.at(x, y, c);
  EXPECT_EQ(differing, 0);
}

// Sorted by view depth, the centre column's cascade channel never decreases
// (c + w is continuous and rising, shadow_cascade.glsl), and each of the 4
// cascades is read somewhere in the image.
TEST(RasterCascades, CascadeChannelRisesWithDepth) {
  const Scene scene = grazing(128);
  const RenderResult r = test::render_raster(scene, {{"shadow.cascades", 4}, {"shadow.resolution", 512}});
  test::save_if_failed(r.image, "cascades_channel");
  const int channel = r.image.channel("cascade.sun");
  std::vector<std::pair<float, float>> column;  // (view depth, cascade channel)
  const int x = r.image.width() / 2;
  for (int y = 0; y < r.image.height(); ++y)
    if (const auto p = test::pixel_position(scene, r.image, x, y))
      column.emplace_back(view_depth(scene.camera, *p), r.image.at(x, y, channel));
  ASSERT_GT(column.size(), 64u);  // the floor and casters fill the column below the horizon (96 of 128 measured)
  std::sort(column.begin(), column.end());
  for (std::size_t i = 1; i < column.size(); ++i)
    EXPECT_GE(column[i].second, column[i - 1].second - 1e-4f)  // float rounding of the blend weight only
        << "depth " << column[i - 1].first << " → " << column[i].first;
  std::set<int> cascades;
  for (int y = 0; y < r.image.height(); ++y)
    for (int xx = 0; xx < r.image.width(); ++xx)
      if (r.image.at(xx, y, channel) >= 0.0f) cascades.insert(int(std::floor(r.image.at(xx, y, channel))));
  EXPECT_EQ(cascades, (std::set<int>{0, 1, 2, 3}));
}

// Near the camera (pixels that read cascades 0 and 1: on this camera cascade
// 0 covers only lit floor, 3456 of 27343 pixels at 192², no shadow boundary)
// the map's texels are a fraction of the single map's, so the shadow boundary
// disagrees with an exact ray cast on fewer pixels: 4 cascades against 1 at
// the same 512² map. Measured: 369 against 154 of 18280 pixels.
TEST(RasterCascades, NearShadowsAreSharperWithCascades) {
  const Scene scene = grazing(192);
  const SettingList common = {{"shadow.resolution", 512}, {"shadow.bias", "slope+normal_offset"}};
  SettingList four = common;
  four.emplace_back("shadow.cascades", 4);
  const RenderResult one = test::render_raster(scene, common);
  const RenderResult cascaded = test::render_raster(scene, four);
  const int channel = cascaded.image.channel("cascade.sun");
  const int v1 = one.image.channel("visibility.sun"), v4 = cascaded.image.channel("visibility.sun");
  const Light& sun = scene.lights[0];
  int pixels = 0, wrong_one = 0, wrong_four = 0;
  int by_cascade[4][3] = {};
  for (int y = 0; y < scene.camera.height; ++y)
    for (int x = 0; x < scene.camera.width; ++x) {
      const float cc = cascaded.image.at(x, y, channel);
      if (cc < 0.0f) continue;
      const auto p = test::pixel_position(scene, cascaded.image, x, y);
      if (!p) continue;
      const glm::vec3 n(cascaded.image.at(x, y, cascaded.image.channel("normal.X")),
                        cascaded.image.at(x, y, cascaded.image.channel("normal.Y")),
                        cascaded.image.at(x, y, cascaded.image.channel("normal.Z")));
      if (glm::dot(n, -sun.direction) <= 0.05f) continue;  // facing away: both say 0
      const bool lit = test::ray_cast_visibility(scene, sun, *p, n) > 0.5f;
      const int k = std::min(int(cc), 3);
      by_cascade[k][0]++;
      by_cascade[k][1] += (one.image.at(x, y, v1) > 0.5f) != lit;
      by_cascade[k][2] += (cascaded.image.at(x, y, v4) > 0.5f) != lit;
      if (cc >= 2.0f) continue;  // the near half: cascades 0 and 1 (0 alone holds only lit floor here)
      ++pixels;
      wrong_one += (one.image.at(x, y, v1) > 0.5f) != lit;
      wrong_four += (cascaded.image.at(x, y, v4) > 0.5f) != lit;
    }
  for (int k = 0; k < 4; ++k) std::printf("cascade %d: %d px, wrong 1c %d, 4c %d\n", k, by_cascade[k][0], by_cascade[k][1], by_cascade[k][2]);
  test::save_if_failed(cascaded.image, "cascades_near");
  std::printf("near pixels %d: disagreeing with the ray cast, 1 cascade %d, 4 cascades %d\n", pixels, wrong_one,
              wrong_four);
  ASSERT_GT(pixels, 10000);  // cascades 0 and 1 cover the near floor and the crate's and slab's shadows
  EXPECT_GT(wrong_one, 100);  // the single 512² map's texels show on the boundary
  // At most 60 % of the single map's errors (measured 42 %): the texels are smaller, not just different.
  EXPECT_LT(double(wrong_four), 0.6 * double(wrong_one));
}

TEST(RasterCascades, ReceiverPlaneAcneStaysNearTheSingleMaps) {
  // The receiver-plane epsilon is a number of depth steps: with each
  // cascade's depth range ending at its slice, a near cascade's steps were
  // shorter in world units and the floor of the grazing scene got speckled
  // acne (3.0 % of lit pixels at 256² against 0.8 % with one map). With the
  // scene's range in every cascade (raster/shadow/cascades.cpp) it halved,
  // and the rest was the plane gradient's precision: taken as a difference
  // of two points projected a texel apart, it lost most of its bits in
  // float32, and the more the smaller the texel (shadow_receiver.glsl's
  // shadow_map_derivative_2d). The flat floor shows both; the ball's acne
  // is the shading normal's (shadow_receiver.glsl) and is counted apart.
  // Acne counts pixels the exact ray cast lights but the rasterizer shadows.
  const Scene scene = grazing(192);
  const SettingList common = {{"shadow.bias", "receiver_plane"}};
  SettingList four = common;
  four.emplace_back("shadow.cascades", 4);
  const RenderResult one = test::render_raster(scene, common), cascaded = test::render_raster(scene, four);
  const int v1 = one.image.channel("visibility.sun"), v4 = cascaded.image.channel("visibility.sun");
  const int id = cascaded.image.channel("objectid");
  const float floor_id = 1.0f;  // the scene's first shape
  const Light& sun = scene.lights[0];
  int lit = 0, acne_one = 0, acne_four = 0, floor_lit = 0, floor_one = 0, floor_four = 0;
  for (int y = 0; y < scene.camera.height; ++y)
    for (int x = 0; x < scene.camera.width; ++x) {
      const auto p = test::pixel_position(scene, cascaded.image, x, y);
      if (!p) continue;
      const glm::vec3 n(cascaded.image.at(x, y, cascaded.image.channel("normal.X")),
                        cascaded.image.at(x, y, cascaded.image.channel("normal.Y")),
                        cascaded.image.at(x, y, cascaded.image.channel("normal.Z")));
      if (glm::dot(n, -sun.direction) <= 0.05f) continue;
      if (test::ray_cast_visibility(scene, sun, *p, n) <= 0.5f) continue;
      const bool on_floor = cascaded.image.at(x, y, id) == floor_id;
      const bool a1 = one.image.at(x, y, v1) < 0.5f, a4 = cascaded.image.at(x, y, v4) < 0.5f;
      ++lit;
      acne_one += a1;
      acne_four += a4;
      floor_lit += on_floor;
      floor_one += on_floor && a1;
      floor_four += on_floor && a4;
    }
  std::printf("receiver_plane acne: one map %d, 4 cascades %d of %d lit pixels; on the floor %d, %d of %d\n",
              acne_one, acne_four, lit, floor_one, floor_four, floor_lit);
  ASSERT_GT(floor_lit, 10000);
  ASSERT_GT(acne_one, 50);
  // Measured: on the floor, one map 31 and 4 cascades 33 of 22 998 lit
  // pixels, against 69 and 239 with the differenced gradient; everywhere
  // 188 and 237 of 25 560, against 230 and 454 (838 with each slice's own
  // depth range). 1.6× on the floor (a floor of 20 pixels keeps a handful
  // of speckles from failing it) and 1.5× everywhere both fail on the
  // differenced gradient.
  EXPECT_LE(double(floor_four), 1.6 * double(std::max(floor_one, 20)));
  EXPECT_LE(double(acne_four), 1.5 * double(acne_one));
}

}  // namespace
}  // namespace duo::raster
