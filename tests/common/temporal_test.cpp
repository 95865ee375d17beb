// Temporal metrics on constructed sequences whose answers are known: a
// static pair gives 0, a one-pixel toggle its known rate and instability, an
// edge that both sequences follow 0, and one only the test moves its count.
#include <gtest/gtest.h>

#include <cmath>

#include "common/metrics/temporal.h"
#include "common/render/scene_description.h"
#include "common/util/error.h"

namespace duo {
namespace {

// A w × h frame: beauty `grey` everywhere, visibility.sun lit left of `edge`,
// objectid 1; `toggle`: pixel (0, 0) with visibility 0 and beauty 1.
Image frame(int w, int h, float grey, int edge, bool toggle = false) {
  Image image(w, h, {"R", "G", "B", "visibility.sun", "objectid"});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = grey;
      image.at(x, y, 3) = x < edge ? 1.0f : 0.0f;
      image.at(x, y, 4) = 1.0f;
    }
  if (toggle) {
    for (int c = 0; c < 3; ++c) image.at(0, 0, c) = 1.0f;
    image.at(0, 0, 3) = 0.0f;
  }
  return image;
}

TEST(Temporal, AStaticPairIsStable) {
  TemporalAccumulator a;
  for (int t = 0; t < 4; ++t) a.add(frame(8, 4, 0.3f, 4), frame(8, 4, 0.5f, 2));
  const TemporalResult r = a.result();
  EXPECT_EQ(r.steps, 3);
  EXPECT_EQ(r.on_screen.instability, 0.0) << "different images, but neither changes";
  EXPECT_EQ(r.on_screen.flip_rate.at("sun"), 0.0);
  EXPECT_EQ(r.on_screen.missed_flip_rate.at("sun"), 0.0);
}

TEST(Temporal, AOnePixelToggleHasItsKnownRate) {
  // The test's pixel (0, 0) of 32 toggles every frame (lit 1 → 0, beauty
  // 0.2 → 1); the reference holds still. Each of 3 steps flips 1 of 32
  // pixels, and moves its luminance by 0.8: instability 0.8 / 32.
  TemporalAccumulator a;
  for (int t = 0; t < 4; ++t) a.add(frame(8, 4, 0.2f, 8), frame(8, 4, 0.2f, 8, t % 2 == 1));
  const TemporalResult r = a.result();
  EXPECT_DOUBLE_EQ(r.on_screen.flip_rate.at("sun"), 1.0 / 32.0);
  EXPECT_EQ(r.on_screen.missed_flip_rate.at("sun"), 0.0) << "the reference never flips";
  EXPECT_NEAR(r.on_screen.instability, 0.8 / 32.0, 1e-7);
  EXPECT_NEAR(r.on_screen.instability_map[0], 0.8, 1e-6) << "the pixel that toggles";
  EXPECT_EQ(r.on_screen.instability_map[1], 0.0f);
}

TEST(Temporal, AnEdgeBothFollowIsStableAndOneOnlyTheTestMovesIsNot) {
  TemporalAccumulator followed, lagging;
  for (int t = 0; t < 5; ++t) {
    followed.add(frame(10, 2, 0.4f, 2 + t), frame(10, 2, 0.4f, 2 + t));
    lagging.add(frame(10, 2, 0.4f, 4), frame(10, 2, 0.4f, 2 + t));  // the reference's edge stays
  }
  EXPECT_EQ(followed.result().on_screen.flip_rate.at("sun"), 0.0);
  EXPECT_EQ(followed.result().on_screen.missed_flip_rate.at("sun"), 0.0);
  // The test's edge moves a column (2 of 20 pixels) a step the reference does not.
  EXPECT_DOUBLE_EQ(lagging.result().on_screen.flip_rate.at("sun"), 2.0 / 20.0);
}

TEST(Temporal, AFrozenShadowMissesEveryFlipTheReferenceMakes) {
  // The reference's edge moves a column a step (2 of 20 pixels flip); the
  // test's is frozen where it started, as a shadow baked once: no spurious
  // flip, every one of the reference's missed.
  TemporalAccumulator frozen;
  for (int t = 0; t < 5; ++t) frozen.add(frame(10, 2, 0.4f, 2 + t), frame(10, 2, 0.4f, 2));
  const TemporalResult r = frozen.result();
  EXPECT_EQ(r.on_screen.flip_rate.at("sun"), 0.0);
  EXPECT_DOUBLE_EQ(r.on_screen.missed_flip_rate.at("sun"), 2.0 / 20.0);
}

// A 4 × 2 frame with `ao` `base` everywhere but pixel (1, 0), which is
// `flicker`; pixel (3, 1) is background (objectid 0).
Image ao_frame(float base, float flicker) {
  Image image(4, 2, {"R", "G", "B", "ao", "objectid"});
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) {
      image.at(x, y, 3) = x == 1 && y == 0 ? flicker : base;
      image.at(x, y, 4) = x == 3 && y == 1 ? 0.0f : 1.0f;
    }
  return image;
}

TEST(Temporal, AoFlickerOnlyTheTestHasIsItsMeanChange) {
  // The reference's AO darkens everywhere by 0.1 a step, and the test's
  // follows; the test's pixel (1, 0) also alternates 0.9 / 0.5 on top. Of 7
  // geometry pixels (the background one is not judged, though its AO jumps),
  // one departs by 0.4 a step: 0.4 / 7.
  TemporalAccumulator a, plain;
  for (int t = 0; t < 4; ++t) {
    const float base = 1.0f - 0.1f * float(t);
    Image test = ao_frame(base, base - (t % 2 ? 0.4f : 0.0f));
    test.at(3, 1, 3) = t % 2 ? 0.0f : 1.0f;
    a.add(ao_frame(base, base), test);
  }
  ASSERT_TRUE(a.result().on_screen.ao_instability.has_value());
  EXPECT_NEAR(*a.result().on_screen.ao_instability, 0.4 / 7.0, 1e-6);
  const std::vector<float>& map = a.result().on_screen.ao_instability_map;
  ASSERT_EQ(map.size(), 8u);
  EXPECT_NEAR(map[1], 0.4f, 1e-6f) << "the flickering pixel, every step";
  EXPECT_EQ(map[7], 0.0f) << "the background pixel is not judged";
  EXPECT_EQ(map[0], 0.0f);
  for (int t = 0; t < 2; ++t) plain.add(frame(8, 4, 0.3f, 4), frame(8, 4, 0.3f, 4));
  EXPECT_FALSE(plain.result().on_screen.ao_instability.has_value()) << "no ao channel, no AO instability";
  EXPECT_TRUE(plain.result().on_screen.ao_instability_map.empty());
}

// A plane z = 0 seen square-on by a 32 × 16 camera at z = 5 (vfov 60°)
// panned by `pan` pixels' width of the plane: each pixel carries its world
// point's value, the reference's 0.5 + 0.1·x and the test's that plus an
// error fixed to the plane (0.2 on every other half metre) plus `flicker`.
Image plane_frame(float pan, bool test, float flicker) {
  const float pixel = 5.0f * std::tan(glm::radians(30.0f)) / 8.0f;  // world x per pixel on the plane
  Scene scene;
  scene.camera.position = {pan * pixel, 0.0f, 5.0f};
  scene.camera.look_at = {pan * pixel, 0.0f, 0.0f};
  scene.camera.vfov_deg = 60.0f;
  scene.camera.width = 32, scene.camera.height = 16;
  Image image(32, 16, {"R", "G", "B", "depth", "objectid"});
  const PrimaryRays rays(scene.camera);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 32; ++x) {
      const glm::vec3 d = rays.direction(float(x) + 0.5f, float(y) + 0.5f);
      const float t = 5.0f / -d.z;
      const glm::vec3 p = scene.camera.position + t * d;
      float v = 0.5f + 0.1f * p.x;
      if (test) v += (int(std::floor(p.x * 2.0f)) & 1 ? 0.2f : 0.0f) + flicker;
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = v;
      image.at(x, y, 3) = t;
      image.at(x, y, 4) = 1.0f;
    }
  describe_scene(scene, image);
  return image;
}

TEST(Temporal, ReprojectedAnErrorFixedToTheSurfaceIsStableAndFlickerIsNot) {
  TemporalAccumulator fixed, flickering;
  for (int t = 0; t < 4; ++t) {
    fixed.add(plane_frame(float(t), false, 0.0f), plane_frame(float(t), true, 0.0f));
    flickering.add(plane_frame(float(t), false, 0.0f), plane_frame(float(t), true, t % 2 ? 0.3f : 0.0f));
  }
  const TemporalResult a = fixed.result(), b = flickering.result();
  ASSERT_TRUE(a.reprojected.has_value()) << "depth and cameras: reprojected";
  // The pan brings one new column a step (the right edge), and a pixel whose
  // bilinear square at t − 1 leaves the image (the last row and column) is
  // not judged: 30 × 15 of 32 × 16 pixels, or a row or column more where a
  // centre lands a rounding error inside.
  EXPECT_GE(a.reprojected->judged, 30.0 * 15.0 / 512.0);
  EXPECT_LE(a.reprojected->judged, 31.0 * 16.0 / 512.0);
  EXPECT_LT(a.reprojected->instability, 1e-6) << "the error moves with the plane";
  EXPECT_GT(a.on_screen.instability, 0.01) << "on screen the same error swims across the pixels";
  EXPECT_NEAR(b.reprojected->instability, 0.3, 1e-5) << "every judged pixel changes 0.3 a step that the reference does not";
  EXPECT_FALSE(TemporalAccumulator().result().reprojected.has_value());
  TemporalAccumulator plain;
  plain.add(frame(8, 4, 0.3f, 4), frame(8, 4, 0.3f, 4));
  EXPECT_FALSE(plain.result().reprojected.has_value()) << "no depth or camera, no reprojection";
}

TEST(Temporal, FramesOfAnotherSizeAreAnError) {
  TemporalAccumulator a;
  a.add(frame(8, 4, 0.3f, 4), frame(8, 4, 0.3f, 4));
  EXPECT_THROW(a.add(frame(4, 4, 0.3f, 4), frame(4, 4, 0.3f, 4)), InputError);
  EXPECT_THROW(a.add(frame(8, 4, 0.3f, 4), frame(4, 4, 0.3f, 4)), InputError);
}

}  // namespace
}  // namespace duo
