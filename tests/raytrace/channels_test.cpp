// The non-beauty channels: names and order, depth, normal, albedo, objectid,
// the background, and the image's orientation.
#include <cmath>

#include <gtest/gtest.h>

#include "common/render/channels.h"
#include "tests/support/scene_builders.h"
#include "tests/support/test_output.h"
#include "test_scene.h"

namespace duo::test {
namespace {

// A camera at the origin looking down -z at a wall (the quad z = -wall_z, facing +z).
Scene wall_scene(float wall_z, int width, int height) {
  Scene scene;
  scene.camera = camera({0, 0, 0}, {0, 0, -1}, width, height);
  const float s = 100.0f;
  add_mesh(scene, make_quad({glm::vec3(-s, -s, -wall_z), glm::vec3(s, -s, -wall_z), glm::vec3(s, s, -wall_z),
                             glm::vec3(-s, s, -wall_z)}),
           add_material(scene, diffuse({0.2f, 0.4f, 0.6f})), "wall");
  return scene;
}

TEST(RaytraceChannels, AreTheStandardOnesInOrder) {
  Scene scene = wall_scene(5, 4, 4);
  scene.lights.push_back(directional("key", {0, 0, -1}, glm::vec3(1)));
  scene.lights.push_back(point("fill", {0, 0, 0}, glm::vec3(1)));
  const RenderResult result = render(scene);
  // The standard channels first, then the Whitted integrator's own.
  std::vector<std::string> expected = channels::standard(scene);
  for (const char* c : {"reflection.R", "reflection.G", "reflection.B"}) expected.push_back(c);
  EXPECT_EQ(result.image.channels(), expected);
  EXPECT_EQ(result.image.width(), 4);
  EXPECT_EQ(result.image.height(), 4);
}

TEST(RaytraceChannels, DepthIsTheDistanceAlongThePrimaryRay) {
  // Tolerance 1e-5 relative: Embree computes t as a quotient of float dot
  // products (a few ulps, ~1e-6); a depth along the view axis instead of along
  // the ray would be off by up to 1/cos(26°) - 1 = 11 % at the corners.
  const float wall_z = 7.0f;
  const Scene scene = wall_scene(wall_z, 48, 32);
  const Image image = render(scene).image;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const float expected = wall_z / -pixel_direction(scene.camera, x, y).z;
      ASSERT_NEAR(value(image, x, y, "depth"), expected, 1e-5f * expected) << "(" << x << ", " << y << ")";
    }
}

TEST(RaytraceChannels, ObjectIdNormalAndAlbedoOfTheVisibleShape) {
  Scene scene;
  scene.camera = camera({0, 0, 6}, {0, 0, 0}, 64, 64);
  const std::uint32_t red = add_material(scene, diffuse({0.8f, 0.1f, 0.1f}));
  const std::uint32_t box = add_mesh(scene, translated(make_box(glm::vec3(1.5f)), {-1.2f, 0, 0}), red, "box");
  const glm::vec3 centre(1.2f, 0, 0);
  const std::uint32_t ball =
      add_mesh(scene, translated(make_sphere(0.8f, 4), centre), add_material(scene, mirror(glm::vec3(0.5f))), "ball");
  const Image image = render(scene).image;

  int box_pixels = 0, ball_pixels = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const float id = value(image, x, y, "objectid");
      const glm::vec3 n(value(image, x, y, "normal.X"), value(image, x, y, "normal.Y"), value(image, x, y, "normal.Z"));
      const glm::vec3 d = pixel_direction(scene.camera, x, y);
      if (id == 0.0f) continue;
      ASSERT_NEAR(glm::length(n), 1.0f, 1e-6f) << "normals are unit (float rounding of normalize)";
      if (id == float(box)) {
        ++box_pixels;
        // Only the box's front face is seen from straight ahead... except the
        // right-hand side face, seen edge-on from the left. Either way, flat
        // box normals are axis vectors exactly.
        EXPECT_TRUE(n == glm::vec3(0, 0, 1) || n == glm::vec3(1, 0, 0)) << n.x << " " << n.y << " " << n.z;
        EXPECT_EQ(value(image, x, y, "albedo.R"), 0.8f);
      } else {
        ASSERT_EQ(id, float(ball));
        ++ball_pixels;
        // Interpolated icosphere normals (subdivision 4: ~4° between vertices) are
        // within a few degrees of the true radial normal: cos > 0.995.
        const glm::vec3 p = scene.camera.position + value(image, x, y, "depth") * d;
        EXPECT_GT(glm::dot(n, glm::normalize(p - centre)), 0.995f) << "(" << x << ", " << y << ")";
        EXPECT_EQ(value(image, x, y, "albedo.G"), 0.5f);  // mirror: its reflectance
      }
      EXPECT_LT(glm::dot(n, d), 0.0f) << "normal faces the camera";
    }
  EXPECT_GT(box_pixels, 200);
  EXPECT_GT(ball_pixels, 200);
  save_if_failed(image, "raytrace_objectid_normal");
}

TEST(RaytraceChannels, BackgroundIsEnvironmentAndZeros) {
  Scene scene = wall_scene(5, 8, 8);
  scene.meshes.clear();  // nothing to see
  scene.environment.radiance = {0.25f, 0.5f, 1.0f};
  scene.lights.push_back(directional("sun", {0, -1, 0}, glm::vec3(1)));
  const Image image = render(scene).image;
  const std::vector<std::string>& names = image.channels();
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      for (int c = 0; c < image.channel_count(); ++c) {
        const float expected = c < 3 ? scene.environment.radiance[c] : 0.0f;
        EXPECT_EQ(image.at(x, y, c), expected) << names[c];
      }
}

TEST(RaytraceChannels, NormalIsFlippedToFaceTheCameraAndShadesThatSide) {
  // A wall whose vertex normals point away from the camera (-z), lit from the
  // camera's side: the rasterizer flips its interpolated normals the same way.
  Scene scene = wall_scene(5, 16, 16);
  for (glm::vec3& n : scene.meshes[0].normals) n = -n;
  scene.lights.push_back(directional("front", {0, 0, -1}, glm::vec3(2)));
  const Image image = render(scene).image;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      EXPECT_EQ(value(image, x, y, "normal.Z"), 1.0f);
      EXPECT_GT(value(image, x, y, "R"), 0.0f) << "lit from the side the camera sees";
    }
}

TEST(RaytraceChannels, RowZeroIsTheTopOfTheImage) {
  // A quad covering only the upper half of the view (world y in [0, 100]).
  Scene scene = wall_scene(5, 16, 16);
  for (glm::vec3& p : scene.meshes[0].positions) p.y = std::max(p.y, 0.0f);
  const Image image = render(scene).image;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x)
      EXPECT_EQ(value(image, x, y, "objectid"), y < 8 ? 1.0f : 0.0f) << "row " << y;
}

}  // namespace
}  // namespace duo::test
