// Shadow artefact analysis on hand-made visibility images whose answers can be
// counted by hand, and the distance transform against brute force.
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "common/render/channels.h"
#include "common/metrics/comparison.h"
#include "common/metrics/distance_transform.h"
#include "common/render/scene_description.h"

namespace duo {
namespace {

// A w×h view straight down onto a floor lit straight from above by "sun";
// every pixel sees object 1, normal +y, visibility vis(x, y).
Image floor_image(int w, int h, const std::function<float(int, int)>& vis) {
  Scene scene;
  scene.camera = {{0, 10, 0}, {0, 0, 0}, {0, 0, -1}, 40.0f, w, h};
  Material white;
  white.name = "white";
  white.albedo = glm::vec3(0.5f);
  scene.materials.push_back(white);
  scene.lights.push_back({"sun", LightType::Directional, {}, {0, -1, 0}, glm::vec3(1.0f)});
  TriangleMesh floor;
  floor.name = "floor";
  floor.object_id = 1;
  scene.meshes.push_back(floor);
  Image img(w, h, channels::standard(scene));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      img.at(x, y, img.channel("depth")) = 10.0f;
      img.at(x, y, img.channel("normal.Y")) = 1.0f;
      img.at(x, y, img.channel("objectid")) = 1.0f;
      img.at(x, y, img.channel("visibility.sun")) = vis(x, y);
    }
  describe_scene(scene, img);
  return img;
}

// 20×10, shadowed where x < edge.
Image floor_image(int edge) {
  return floor_image(20, 10, [edge](int x, int) { return x < edge ? 0.0f : 1.0f; });
}

TEST(ShadowArtefacts, AShiftedEdgeIsEdgeErrorNotAcne) {
  // The rasterizer's shadow edge is 3 pixels right of the reference's:
  // columns 10, 11, 12 are lit by the ray tracer and shadowed by the map, all
  // within 3 px of the reference's boundary (columns 9 and 10): edge error.
  const Comparison c = compare_images(floor_image(10), floor_image(13));
  ASSERT_EQ(c.shadows.size(), 1u);
  const ShadowArtefacts& s = c.shadows[0];
  EXPECT_EQ(s.facing_pixels, 200u);
  // The edge band: columns 7…12 (distance 2, 1, 0, 0, 1, 2); the interior the other 14.
  EXPECT_EQ(s.edge_pixels, 60u);
  EXPECT_EQ(s.interior_pixels, 140u);
  EXPECT_DOUBLE_EQ(s.acne_rate, 0.0);
  EXPECT_DOUBLE_EQ(s.leak_rate, 0.0);
  EXPECT_DOUBLE_EQ(s.edge_error_rate, 0.5);
  EXPECT_DOUBLE_EQ(*s.lit_deficit, 0.0);
  EXPECT_DOUBLE_EQ(*s.shadow_excess, 0.0);
  EXPECT_NEAR(s.visibility_rmse, std::sqrt(3.0 / 20.0), 1e-12);
  // Boundaries: reference columns 9 and 10, test 12 and 13. Directed distances:
  // 12→10 = 2, 13→10 = 3, 9→12 = 3, 10→12 = 2, ten rows each: 20 twos and 20
  // threes, so p50 (the 20th) 2, p95 (the 38th) 3, mean 2.5, Hausdorff 3.
  EXPECT_NEAR(*s.boundary_p50_px, 2.0, 1e-6);
  EXPECT_NEAR(*s.boundary_p95_px, 3.0, 1e-6);
  EXPECT_NEAR(*s.boundary_mean_px, 2.5, 1e-6);
  EXPECT_NEAR(*s.boundary_hausdorff_px, 3.0, 1e-6);
  // N·L = 1 everywhere: the top bin holds the interior, without acne.
  EXPECT_EQ(s.by_ndotl[9].pixels, 140u);
  EXPECT_DOUBLE_EQ(s.by_ndotl[9].acne_rate, 0.0);
  // By distance to the reference boundary, every flip: [0,1) holds columns 9,
  // 10 (one acne), [1,2) columns 8, 11 (one acne), [2,4) columns 6, 7, 12, 13
  // (one acne of four).
  EXPECT_EQ(s.by_boundary_distance[0].pixels, 20u);
  EXPECT_DOUBLE_EQ(s.by_boundary_distance[0].acne_rate, 0.5);
  EXPECT_DOUBLE_EQ(s.by_boundary_distance[1].acne_rate, 0.5);
  EXPECT_EQ(s.by_boundary_distance[2].pixels, 40u);
  EXPECT_DOUBLE_EQ(s.by_boundary_distance[2].acne_rate, 0.25);
  EXPECT_EQ(s.classes[10], 3);
  EXPECT_EQ(s.classes[9], 0);
}

TEST(ShadowArtefacts, TheReverseIsEdgeErrorToo) {
  const ShadowArtefacts s = compare_images(floor_image(13), floor_image(10)).shadows.at(0);
  EXPECT_DOUBLE_EQ(s.acne_rate, 0.0);
  EXPECT_DOUBLE_EQ(s.leak_rate, 0.0);
  EXPECT_DOUBLE_EQ(s.edge_error_rate, 0.5);  // columns 10, 11, 12 of 10…15
  EXPECT_NEAR(*s.boundary_hausdorff_px, 3.0, 1e-6);  // symmetric
}

TEST(ShadowArtefacts, PixelsFacingAwayAreNotAnalysed) {
  Image ref = floor_image(10), test = floor_image(13);
  for (int y = 0; y < 10; ++y) ref.at(11, y, ref.channel("normal.Y")) = -1.0f;  // column 11 faces away
  const ShadowArtefacts s = compare_images(ref, test).shadows.at(0);
  EXPECT_EQ(s.facing_pixels, 190u);
  EXPECT_EQ(s.edge_pixels, 50u);
  EXPECT_DOUBLE_EQ(s.edge_error_rate, 20.0 / 50.0);
}

TEST(ShadowArtefacts, IdenticalVisibilityHasNoArtefacts) {
  const ShadowArtefacts s = compare_images(floor_image(7), floor_image(7)).shadows.at(0);
  EXPECT_EQ(s.acne_rate + s.leak_rate + s.edge_error_rate + s.visibility_rmse, 0.0);
  EXPECT_EQ(*s.lit_deficit + *s.shadow_excess, 0.0);
  EXPECT_EQ(*s.boundary_p50_px + *s.boundary_p95_px + *s.boundary_mean_px + *s.boundary_hausdorff_px, 0.0);
}

TEST(ShadowArtefacts, WithoutAReferenceBoundaryEveryPixelIsInterior) {
  // The reference lights everything; the test shadows columns 0…4.
  const ShadowArtefacts s = compare_images(floor_image(0), floor_image(5)).shadows.at(0);
  EXPECT_FALSE(s.boundary_p50_px.has_value());
  EXPECT_EQ(s.interior_pixels, 200u);
  EXPECT_DOUBLE_EQ(s.acne_rate, 0.25);
  EXPECT_DOUBLE_EQ(*s.lit_deficit, 0.25);
  EXPECT_FALSE(s.shadow_excess.has_value());  // no interior pixel the reference shadows
}

// The constructed cases of issue 19, on a 60 × 40 floor whose reference
// shadows the rectangle x in [10, 30), y in [10, 30) (boundary: its outline
// and the ring just outside it).
float square_shadow(int x, int y) { return x >= 10 && x < 30 && y >= 10 && y < 30 ? 0.0f : 1.0f; }
const Image& square_reference() {
  static const Image image = floor_image(60, 40, square_shadow);
  return image;
}

// The test's visibility is the reference's × 0.6 everywhere: nothing flips at
// 0.5 (acne, leak and boundary distance read 0), and the continuous measure
// sees the whole partial acne: 0.4 on every fully lit interior pixel.
TEST(ShadowArtefacts, PartialAcneIsTheLitDeficit) {
  const Image test = floor_image(60, 40, [](int x, int y) { return 0.6f * square_shadow(x, y); });
  const ShadowArtefacts s = compare_images(square_reference(), test).shadows.at(0);
  EXPECT_DOUBLE_EQ(s.acne_rate, 0.0);
  EXPECT_DOUBLE_EQ(s.leak_rate, 0.0);
  EXPECT_DOUBLE_EQ(*s.boundary_p95_px, 0.0);
  EXPECT_NEAR(*s.lit_deficit, 0.4, 1e-6);
  EXPECT_DOUBLE_EQ(*s.shadow_excess, 0.0);
}

// One acne pixel far from the shadow: one interior flip, lit_deficit 1/N; the
// percentiles stay 0 while the Hausdorff distance jumps to its distance.
TEST(ShadowArtefacts, OneSpeckleCannotMoveTheBoundaryPercentiles) {
  const Image test = floor_image(60, 40, [](int x, int y) { return x == 50 && y == 20 ? 0.0f : square_shadow(x, y); });
  const ShadowArtefacts s = compare_images(square_reference(), test).shadows.at(0);
  EXPECT_DOUBLE_EQ(s.acne_rate, 1.0 / double(s.interior_pixels));
  // The lit interior: every interior pixel but the square's 14 × 14 shadowed ones.
  EXPECT_NEAR(*s.lit_deficit, 1.0 / double(s.interior_pixels - 196), 1e-12);
  EXPECT_DOUBLE_EQ(*s.boundary_p50_px, 0.0);
  EXPECT_DOUBLE_EQ(*s.boundary_p95_px, 0.0);
  // The speckle's boundary pixels (itself and its 4 neighbours) lie 19–21 px
  // from the square's ring (x = 30 is the nearest boundary column).
  EXPECT_GE(*s.boundary_hausdorff_px, 19.0);
}

// The whole shadow 2 px to the right: its flips (two columns each side, the
// full height) all lie in the edge band.
TEST(ShadowArtefacts, ATwoPixelShiftIsEdgeErrorAndTwoPixelsOfBoundary) {
  const Image test = floor_image(60, 40, [](int x, int y) { return square_shadow(x - 2, y); });
  const ShadowArtefacts s = compare_images(square_reference(), test).shadows.at(0);
  EXPECT_DOUBLE_EQ(s.acne_rate, 0.0);
  EXPECT_DOUBLE_EQ(s.leak_rate, 0.0);
  EXPECT_GT(s.edge_error_rate, 0.0);
  EXPECT_DOUBLE_EQ(*s.lit_deficit, 0.0);
  EXPECT_DOUBLE_EQ(*s.shadow_excess, 0.0);
  // The left and right sides' boundary pixels are 1 or 2 px from the other
  // image's; the top and bottom ones mostly 0: p50 1, p95 2.
  EXPECT_DOUBLE_EQ(*s.boundary_p50_px, 1.0);
  EXPECT_DOUBLE_EQ(*s.boundary_p95_px, 2.0);
}

// A 10 × 10 lit hole in the middle of the shadow: all its pixels lie 5+ px
// inside the reference's boundary (the square's outline), so all 100 are
// interior leaks, and shadow_excess is 100 / (shadowed interior pixels).
TEST(ShadowArtefacts, AHoleInTheShadowIsALeakAndShadowExcess) {
  const Image test = floor_image(60, 40, [](int x, int y) {
    return x >= 15 && x < 25 && y >= 15 && y < 25 ? 1.0f : square_shadow(x, y);
  });
  const ShadowArtefacts s = compare_images(square_reference(), test).shadows.at(0);
  // The shadowed interior: the square's pixels 3+ px from its boundary ring,
  // x and y in [13, 27): 14 × 14 = 196, of which the hole's 100 leak.
  EXPECT_DOUBLE_EQ(s.leak_rate * double(s.interior_pixels), 100.0);
  EXPECT_NEAR(*s.shadow_excess, 100.0 / 196.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.acne_rate, 0.0);
}

TEST(DistanceTransform, MatchesBruteForce) {
  const int w = 23, h = 17;
  std::vector<std::uint8_t> set(w * h, 0);
  for (int i = 0; i < w * h; ++i) set[i] = (i * 2654435761u >> 28) == 3;  // a sparse scatter
  const std::vector<float> d = distance_transform(set, w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double best = INFINITY;
      for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
          if (set[j * w + i]) best = std::min(best, std::hypot(double(i - x), double(j - y)));
      ASSERT_NEAR(d[y * w + x], best, 1e-5) << x << "," << y;
    }
  EXPECT_TRUE(std::isinf(distance_transform(std::vector<std::uint8_t>(6, 0), 3, 2)[0]));
}

}  // namespace
}  // namespace duo
