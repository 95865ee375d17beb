// Shadow artefact analysis on hand-made visibility images whose answers can be
// counted by hand, and the distance transform against brute force.
#include <cmath>

#include <gtest/gtest.h>

#include "common/image/channels.h"
#include "common/metrics/comparison.h"
#include "common/metrics/distance_transform.h"
#include "common/render/scene_description.h"

namespace duo {
namespace {

// A 20×10 view straight down onto a floor lit straight from above by "sun";
// every pixel sees object 1, normal +y. Visibility: shadowed where x < edge.
Image floor_image(int edge) {
  Scene scene;
  scene.camera = {{0, 10, 0}, {0, 0, 0}, {0, 0, -1}, 40.0f, 20, 10};
  scene.materials.push_back({"white", MaterialType::Diffuse, glm::vec3(0.5f)});
  scene.lights.push_back({"sun", LightType::Directional, {}, {0, -1, 0}, glm::vec3(1.0f)});
  TriangleMesh floor;
  floor.name = "floor";
  floor.object_id = 1;
  scene.meshes.push_back(floor);
  Image img(20, 10, channels::standard(scene));
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 20; ++x) {
      img.at(x, y, img.channel("depth")) = 10.0f;
      img.at(x, y, img.channel("normal.Y")) = 1.0f;
      img.at(x, y, img.channel("objectid")) = 1.0f;
      img.at(x, y, img.channel("visibility.sun")) = x < edge ? 0.0f : 1.0f;
    }
  describe_scene(scene, img);
  return img;
}

TEST(ShadowArtefacts, ShiftedEdgeCountsAcneAndBoundaryDistance) {
  // The rasterizer's shadow edge is 3 pixels right of the reference's: columns
  // 10, 11, 12 are lit by the ray tracer and shadowed by the map — acne.
  const Comparison c = compare_images(floor_image(10), floor_image(13));
  ASSERT_EQ(c.shadows.size(), 1u);
  const ShadowArtefacts& s = c.shadows[0];
  EXPECT_EQ(s.facing_pixels, 200u);
  EXPECT_DOUBLE_EQ(s.acne_rate, 3.0 / 20.0);
  EXPECT_DOUBLE_EQ(s.leak_rate, 0.0);
  EXPECT_NEAR(s.visibility_rmse, std::sqrt(3.0 / 20.0), 1e-12);
  // Boundaries: reference columns 9 and 10, test 12 and 13. Directed distances:
  // 12→10 = 2, 13→10 = 3, 9→12 = 3, 10→12 = 2: mean 2.5, Hausdorff 3.
  EXPECT_NEAR(*s.boundary_mean_px, 2.5, 1e-6);
  EXPECT_NEAR(*s.boundary_hausdorff_px, 3.0, 1e-6);
  // N·L = 1 everywhere: the top bin holds every pixel.
  EXPECT_EQ(s.by_ndotl[9].pixels, 200u);
  EXPECT_DOUBLE_EQ(s.by_ndotl[9].acne_rate, 3.0 / 20.0);
  // By distance to the reference boundary: [0,1) holds columns 9, 10 (one acne),
  // [1,2) columns 8, 11 (one acne), [2,4) columns 6, 7, 12, 13 (one acne of four).
  EXPECT_EQ(s.by_boundary_distance[0].pixels, 20u);
  EXPECT_DOUBLE_EQ(s.by_boundary_distance[0].acne_rate, 0.5);
  EXPECT_DOUBLE_EQ(s.by_boundary_distance[1].acne_rate, 0.5);
  EXPECT_EQ(s.by_boundary_distance[2].pixels, 40u);
  EXPECT_DOUBLE_EQ(s.by_boundary_distance[2].acne_rate, 0.25);
  EXPECT_EQ(s.classes[10], 1);
  EXPECT_EQ(s.classes[9], 0);
}

TEST(ShadowArtefacts, TheReverseIsALeak) {
  const ShadowArtefacts s = compare_images(floor_image(13), floor_image(10)).shadows.at(0);
  EXPECT_DOUBLE_EQ(s.acne_rate, 0.0);
  EXPECT_DOUBLE_EQ(s.leak_rate, 3.0 / 20.0);
  EXPECT_NEAR(*s.boundary_hausdorff_px, 3.0, 1e-6);  // symmetric
}

TEST(ShadowArtefacts, PixelsFacingAwayAreNotAnalysed) {
  Image ref = floor_image(10), test = floor_image(13);
  for (int y = 0; y < 10; ++y) ref.at(11, y, ref.channel("normal.Y")) = -1.0f;  // column 11 faces away
  const ShadowArtefacts s = compare_images(ref, test).shadows.at(0);
  EXPECT_EQ(s.facing_pixels, 190u);
  EXPECT_DOUBLE_EQ(s.acne_rate, 2.0 / 19.0);
}

TEST(ShadowArtefacts, IdenticalVisibilityHasNoArtefacts) {
  const ShadowArtefacts s = compare_images(floor_image(7), floor_image(7)).shadows.at(0);
  EXPECT_EQ(s.acne_rate + s.leak_rate + s.visibility_rmse, 0.0);
  EXPECT_EQ(*s.boundary_mean_px, 0.0);
  EXPECT_EQ(*s.boundary_hausdorff_px, 0.0);
}

TEST(ShadowArtefacts, WithoutAReferenceBoundaryTheDistanceIsAbsent) {
  const ShadowArtefacts s = compare_images(floor_image(0), floor_image(5)).shadows.at(0);
  EXPECT_FALSE(s.boundary_mean_px.has_value());
  EXPECT_DOUBLE_EQ(s.acne_rate, 0.25);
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
