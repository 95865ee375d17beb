// Baked once (scene.h's bake_pose): shadow.technique=lightmap and
// ao.technique=baked bake frame 0 of an animation and carry it through every
// frame. On scenes/moving-crate.json (the crate slides 3 m and turns 45°,
// the sun sinks from 40° to 25°; the camera holds still) at 240 × 160:
//   - at rest (frame 0) the lightmap's shadow is the ray tracer's to within
//     its texels: no acne or leak, the outline within a pixel or two;
//   - at frame 7 the lightmap still shows frame 0's shadow: on the floor
//     pixels both frames see, its visibility is the reference's of frame 0,
//     not of frame 7, while the dynamic shadow map follows frame 7;
//   - the baked AO on those floor pixels is frame 0's, bit for bit.
#include <gtest/gtest.h>

#include "common/metrics/comparison.h"
#include "render_both.h"

namespace duo {
namespace {

Scene crate_frame(int frame) {
  return load_scene(std::filesystem::path(DUO_SCENES_DIR) / "moving-crate.json",
                    {{"camera.width", "240"}, {"camera.height", "160"}}, frame);
}

// Over the pixels that show the floor (objectid 1) in both images: the
// fraction where channel `ca` of `a` and `cb` of `b` differ by more than `by`.
double floor_disagreement(const Image& a, const std::string& ca, const Image& b, const std::string& cb, float by,
                          std::size_t* floor_pixels = nullptr) {
  const int ia = a.channel("objectid"), ib = b.channel("objectid"), va = a.channel(ca), vb = b.channel(cb);
  std::size_t n = 0, differ = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      if (a.at(x, y, ia) != 1.0f || b.at(x, y, ib) != 1.0f) continue;
      ++n;
      differ += std::abs(a.at(x, y, va) - b.at(x, y, vb)) > by;
    }
  if (floor_pixels) *floor_pixels = n;
  return n ? double(differ) / double(n) : 1.0;
}

// Measured (llvmpipe): acne 0, leak 0, boundary p95 1 px. Bound p95 ≤ 2 px:
// the auto lightmap (256 texels over the scene's 22.7 m diagonal, 8.9 cm a
// texel) spans under two pixels of this view at the crate.
TEST(BakedOnce, AtRestTheLightmapIsTheReferencesShadow) {
  const Scene scene = crate_frame(0);
  const RenderResult reference = test::render_raytrace(scene);
  const RenderResult lightmap = test::render_raster(scene, {{"shadow.technique", "lightmap"}});
  const ShadowArtefacts s = compare_images(reference.image, lightmap.image).shadows.at(0);
  EXPECT_EQ(s.acne_rate, 0.0);
  EXPECT_EQ(s.leak_rate, 0.0);
  ASSERT_TRUE(s.boundary_p95_px.has_value());
  EXPECT_LE(*s.boundary_p95_px, 2.0);
}

// Measured (llvmpipe), of 23920 floor pixels: the lightmap at frame 7
// against frame 0's reference 0.02 % (outline pixels), against frame 7's
// 2.69 % (both frames' shadows, each about 1.4 % of the floor, no longer
// overlapping); the shadow map at frame 7 against frame 7's reference 0.00 %.
// Bounds: 0.5 % where the same shadow is expected (outlines only), 1 % where
// the moved one is, over 50 times the outline disagreement.
TEST(BakedOnce, TheLightmapKeepsFrameZerosShadowAndTheShadowMapFollows) {
  const Scene rest = crate_frame(0), moved = crate_frame(7);
  ASSERT_TRUE(moved.bake_pose) << "a frame past 0 carries its bake pose";
  const Image reference_rest = test::render_raytrace(rest).image, reference_moved = test::render_raytrace(moved).image;
  const Image lightmap = test::render_raster(moved, {{"shadow.technique", "lightmap"}}).image;
  const Image dynamic = test::render_raster(moved, {}).image;
  std::size_t floor_pixels = 0;
  const double kept = floor_disagreement(lightmap, "visibility.sun", reference_rest, "visibility.sun", 0.5f, &floor_pixels);
  const double wrong_now = floor_disagreement(lightmap, "visibility.sun", reference_moved, "visibility.sun", 0.5f);
  const double followed = floor_disagreement(dynamic, "visibility.sun", reference_moved, "visibility.sun", 0.5f);
  EXPECT_GT(floor_pixels, 10000u);
  EXPECT_LT(kept, 0.005) << "the lightmap shows frame 0's shadow";
  EXPECT_GT(wrong_now, 0.01) << "which is wrong at frame 7";
  EXPECT_LT(followed, 0.005) << "the shadow map follows";
  std::printf("floor pixels %zu: lightmap vs rest %.4f, vs now %.4f; shadow map vs now %.4f\n", floor_pixels, kept,
              wrong_now, followed);
}

TEST(BakedOnce, BakedAoIsFrameZerosOnTheFloor) {
  const std::vector<std::pair<std::string, nlohmann::json>> baked = {{"ao.technique", "baked"}, {"ao.directions", 32}};
  const Image rest = test::render_raster(crate_frame(0), baked).image;
  const Image moved = test::render_raster(crate_frame(7), baked).image;
  EXPECT_EQ(floor_disagreement(rest, "ao", moved, "ao", 0.0f), 0.0) << "the same bake, the same floor, the same camera";
  // Dynamic AO moves with the crate: the same frames through SSAO differ on the floor.
  const std::vector<std::pair<std::string, nlohmann::json>> ssao = {{"ao.technique", "ssao"}};
  EXPECT_GT(floor_disagreement(test::render_raster(crate_frame(0), ssao).image, "ao",
                               test::render_raster(crate_frame(7), ssao).image, "ao", 0.05f),
            0.005);
}

TEST(BakedOnce, APoseOfOtherMeshesIsAnInputError) {
  Scene scene = crate_frame(3);
  Scene pose = *scene.bake_pose;
  pose.meshes.pop_back();
  scene.bake_pose = std::make_shared<const Scene>(std::move(pose));
  EXPECT_THROW(test::render_raster(scene, {{"shadow.technique", "lightmap"}}), InputError);
  EXPECT_THROW(test::render_raster(scene, {{"ao.technique", "baked"}, {"ao.directions", 4}}), InputError);
}

TEST(BakedOnce, OnlyDirectionalLightsAreBaked) {
  const Scene lamp = test::bundled_scene("point-lamp");
  try {
    test::render_raster(lamp, {{"shadow.technique", "lightmap"}});
    ADD_FAILURE() << "a point light was baked";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("directional lights only"), std::string::npos) << e.what();
  }
  try {
    test::render_raster(crate_frame(0), {{"shadow.technique", "lightmap"}, {"shadow.resolution", 1024}});
    ADD_FAILURE() << "a shadow-map setting was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("contradicts --set shadow.technique=lightmap"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace duo
