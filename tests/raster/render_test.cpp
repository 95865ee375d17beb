// What the rasterizer writes per pixel: beauty by the shared formulas, the
// G-buffer channels for known geometry, the background, and the orientation.
#include <cmath>

#include <gtest/gtest.h>

#include "common/render/channels.h"
#include "common/scene/camera.h"
#include "common/scene/shapes.h"
#include "common/shading/shading.h"
#include "raster/raster_renderer.h"
#include "tests/support/scene_builders.h"
#include "tests/support/test_output.h"
#include "test_scenes.h"

namespace duo::raster {
namespace {

using test::add_material;
using test::add_mesh;
using test::diffuse;

RenderResult render_scene(const Scene& scene) {
  Settings settings;
  return render(scene, settings);
}

// A 4 × 4 quad at y = 0 under a camera looking straight down from height 4
// (60°: the view is 4.6 wide at the ground, so the quad's rim and background show).
Scene ground_scene(const Light& light) {
  Scene scene;
  scene.camera = test::camera({0, 4, 0}, {0, 0, 0}, 96, 96, 60.0f, {0, 0, -1});
  add_mesh(scene, make_quad({glm::vec3(-2, 0, -2), glm::vec3(-2, 0, 2), glm::vec3(2, 0, 2), glm::vec3(2, 0, -2)}),
           add_material(scene, diffuse({0.7f, 0.5f, 0.3f})), "ground");
  scene.lights.push_back(light);
  scene.environment.radiance = glm::vec3(0.05f, 0.1f, 0.2f);
  return scene;
}

// Every covered pixel's beauty is Σ lambert_direct + lambert_ambient evaluated
// in C++ at the pixel's point (reconstructed from the depth channel). The
// shader runs the same formulas in float, so the only difference is the
// reconstructed point (float depth and ray direction, ~1e-6 relative) and
// rounding: 1e-4 relative holds for every light type, including the spot's
// smoothstep ramp, whose gradient turns a 1e-6 change in p into ~1e-5
// (measured worst here: 7e-6 on the spot's ramp, 6e-7 point, 0 directional).
void expect_beauty_matches_formula(const Scene& scene, const std::string& name) {
  const RenderResult r = render_scene(scene);
  const Image& image = r.image;
  const shading::LightParams light = shading::light_params(scene.lights[0]);
  const glm::vec3 albedo = scene.materials[0].albedo;
  int covered = 0, lit = 0, wrong = 0;
  std::string first_wrong;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const std::optional<glm::vec3> p = test::pixel_position(scene, image, x, y);
      if (!p) continue;
      ++covered;
      const glm::vec3 n(0, 1, 0);
      const glm::vec3 expected = shading::lambert_direct(albedo, n, shading::sample_light(light, *p), 1.0f) +
                                 shading::lambert_ambient(albedo, scene.environment.radiance);
      if (expected.r > 1.01f * albedo.r * scene.environment.radiance.r) ++lit;
      for (int c = 0; c < 3; ++c)
        if (std::abs(image.at(x, y, c) - expected[c]) > 1e-4f * expected[c] + 1e-7f && wrong++ == 0)
          first_wrong = "pixel " + std::to_string(x) + "," + std::to_string(y) + " channel " + std::to_string(c) +
                        ": " + std::to_string(image.at(x, y, c)) + " vs " + std::to_string(expected[c]);
    }
  EXPECT_EQ(wrong, 0) << "first: " << first_wrong;
  EXPECT_GT(covered, image.width() * image.height() / 2);
  EXPECT_GT(lit, covered / 4) << "the light should reach much of the quad";
  test::save_if_failed(image, name);
}

TEST(RasterBeauty, DirectionalLightMatchesSharedFormula) {
  expect_beauty_matches_formula(ground_scene(test::directional("sun", {0.3f, -1.0f, 0.2f}, {2.0f, 1.8f, 1.5f})),
                                "beauty_directional");
}

TEST(RasterBeauty, SpotLightMatchesSharedFormula) {
  // The cone's edge (30°–40° at height 3: radius 1.7–2.5) crosses the quad.
  expect_beauty_matches_formula(
      ground_scene(test::spot("spot", {0.2f, 3.0f, 0.1f}, {0, -3, 0}, {20, 15, 10}, 30.0f, 40.0f)),
      "beauty_spot");
}

TEST(RasterBeauty, PointLightMatchesSharedFormula) {
  expect_beauty_matches_formula(ground_scene(test::point("bulb", {-0.5f, 2.0f, 0.5f}, {10, 12, 14})), "beauty_point");
}

TEST(RasterBeauty, MirrorAndEmitterFollowTheContract) {
  // Three quads side by side: diffuse, mirror, emitter. Exact formulas with
  // no light-dependent terms: 1e-6 relative is float rounding.
  Scene scene;
  scene.camera = test::camera({0, 0, 5}, {0, 0, 0}, 96, 96, 40.0f);
  scene.environment.radiance = {0.2f, 0.3f, 0.4f};
  auto quad_at = [](float x0, float x1) {
    return make_quad({glm::vec3(x0, -1, 0), glm::vec3(x1, -1, 0), glm::vec3(x1, 1, 0), glm::vec3(x0, 1, 0)});
  };
  add_mesh(scene, quad_at(-1.5f, -0.5f), add_material(scene, diffuse({0.5f, 0.4f, 0.3f})), "diffuse");
  add_mesh(scene, quad_at(-0.5f, 0.5f), add_material(scene, test::mirror({0.9f, 0.8f, 0.7f})), "mirror");
  test::add_emitter(scene, quad_at(0.5f, 1.5f), {5, 4, 3}, "emitter");
  const RenderResult r = render_scene(scene);
  const Image& image = r.image;
  const int albedo_r = image.channel("albedo.R");
  const int objectid = image.channel("objectid");
  int seen[4] = {0, 0, 0, 0};
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const auto id = int(image.at(x, y, objectid));
      ++seen[id];
      glm::vec3 beauty, albedo;
      if (id == 0) {
        beauty = scene.environment.radiance, albedo = glm::vec3(0.0f);
      } else {
        const Material& m = scene.materials[std::size_t(id - 1)];
        if (m.type == MaterialType::Diffuse)
          beauty = shading::lambert_ambient(m.albedo, scene.environment.radiance), albedo = m.albedo;
        else if (m.type == MaterialType::Mirror)
          beauty = shading::mirror_ambient(m.reflectance, scene.environment.radiance), albedo = m.reflectance;
        else
          beauty = m.radiance, albedo = glm::vec3(0.0f);
      }
      for (int c = 0; c < 3; ++c) {
        ASSERT_NEAR(image.at(x, y, c), beauty[c], 1e-6f * beauty[c]) << "object " << id << " at " << x << "," << y;
        ASSERT_NEAR(image.at(x, y, albedo_r + c), albedo[c], 1e-7f) << "object " << id;
      }
    }
  for (int id = 0; id < 4; ++id) EXPECT_GT(seen[id], 500) << "object " << id << " should be in view";
}

TEST(RasterChannels, LayoutIsTheStandardOne) {
  Scene scene = test::box_over_plane(test::directional("sun", {0, -1, 0}, glm::vec3(1.0f)), 32);
  scene.lights.push_back(test::point("bulb", {0, 5, 0}, glm::vec3(1.0f)));
  const RenderResult r = render_scene(scene);
  EXPECT_EQ(r.image.channels(), channels::standard(scene));
  EXPECT_EQ(r.image.width(), 32);
  EXPECT_EQ(r.image.height(), 32);
}

TEST(RasterChannels, DepthNormalAndIdOfKnownGeometry) {
  // A quad in the plane z = 0 whose normal points away from the camera at
  // z = 6: the channel's normal must still face the camera (0, 0, 1). Depth is
  // the distance along the pixel's primary ray to z = 0, 6/|d.z|: 1e-5
  // relative is float interpolation of the world position.
  Scene scene;
  scene.camera = test::camera({0.3f, -0.2f, 6}, {0.3f, -0.2f, 0}, 80, 80, 50.0f);
  const std::uint32_t id =
      add_mesh(scene, make_quad({glm::vec3(-4, -4, 0), glm::vec3(-4, 4, 0), glm::vec3(4, 4, 0), glm::vec3(4, -4, 0)}),
               add_material(scene, diffuse(glm::vec3(0.5f))), "wall");
  ASSERT_LT(scene.meshes[0].normals[0].z, 0.0f) << "the test wants a back-facing quad";
  const RenderResult r = render_scene(scene);
  const Image& image = r.image;
  const int objectid = image.channel("objectid"), depth = image.channel("depth");
  const int normal_x = image.channel("normal.X"), normal_y = image.channel("normal.Y"),
            normal_z = image.channel("normal.Z");
  int covered = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      if (image.at(x, y, objectid) == 0.0f) continue;
      ++covered;
      EXPECT_EQ(image.at(x, y, objectid), float(id));
      const glm::vec3 d = primary_ray_direction(scene.camera, float(x) + 0.5f, float(y) + 0.5f);
      ASSERT_NEAR(image.at(x, y, depth), 6.0f / std::abs(d.z), 1e-5f * 6.0f / std::abs(d.z));
      ASSERT_NEAR(image.at(x, y, normal_x), 0.0f, 1e-6f);
      ASSERT_NEAR(image.at(x, y, normal_y), 0.0f, 1e-6f);
      ASSERT_NEAR(image.at(x, y, normal_z), 1.0f, 1e-6f);
    }
  EXPECT_EQ(covered, image.width() * image.height()) << "the quad fills the view";
}

TEST(RasterChannels, EdgesLandOnThePixelsThePrimaryRaysPredict) {
  // A quad whose x-edge is at a known place: each pixel is covered exactly when
  // its centre's primary ray hits the quad (GL samples pixel centres). Pixels
  // whose centre ray passes within 1/16 pixel of an edge are skipped: GL snaps
  // vertices to its subpixel grid (at least 4 bits, GL_SUBPIXEL_BITS; llvmpipe
  // has 8), which may move an edge by up to half a grid step.
  Scene scene;
  scene.camera = test::camera({0, 0, 4}, {0, 0, 0}, 64, 64, 45.0f);
  add_mesh(scene, make_quad({glm::vec3(-0.37f, -0.81f, 0), glm::vec3(0.53f, -0.81f, 0), glm::vec3(0.53f, 0.29f, 0),
                             glm::vec3(-0.37f, 0.29f, 0)}),
           add_material(scene, diffuse(glm::vec3(0.5f))), "card");
  const RenderResult r = render_scene(scene);
  const float pixel_size = 2.0f * 4.0f * std::tan(glm::radians(22.5f)) / 64.0f;  // at z = 0
  const int objectid = r.image.channel("objectid");
  int mismatches = 0, covered = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const glm::vec3 d = primary_ray_direction(scene.camera, float(x) + 0.5f, float(y) + 0.5f);
      const glm::vec3 hit = scene.camera.position + d * (4.0f / -d.z);
      const float margin = std::min({std::abs(hit.x + 0.37f), std::abs(hit.x - 0.53f), std::abs(hit.y + 0.81f),
                                     std::abs(hit.y - 0.29f)});
      if (margin < pixel_size / 16.0f) continue;
      const bool inside = hit.x > -0.37f && hit.x < 0.53f && hit.y > -0.81f && hit.y < 0.29f;
      const bool got = r.image.at(x, y, objectid) == 1.0f;
      covered += got;
      mismatches += inside != got;
    }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(covered, 100);
}

TEST(RasterChannels, RowZeroIsTheTop) {
  // A quad only above the camera's axis (world y > 0, camera up +y) must land
  // in rows < height/2 and nowhere else.
  Scene scene;
  scene.camera = test::camera({0, 0, 5}, {0, 0, 0}, 64, 64, 45.0f);
  add_mesh(scene, make_quad({glm::vec3(-1, 0.2f, 0), glm::vec3(1, 0.2f, 0), glm::vec3(1, 1, 0), glm::vec3(-1, 1, 0)}),
           add_material(scene, diffuse(glm::vec3(0.5f))), "upper");
  const RenderResult r = render_scene(scene);
  const int objectid = r.image.channel("objectid");
  int upper = 0, lower = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      if (r.image.at(x, y, objectid) != 0.0f) (y < 32 ? upper : lower)++;
  EXPECT_GT(upper, 100);
  EXPECT_EQ(lower, 0);
}

TEST(RasterChannels, BackgroundIsEnvironmentAndZero) {
  // Beauty = environment radiance exactly; every other channel exactly 0.
  Scene scene = test::box_over_plane(test::directional("sun", {0.2f, -1, 0.1f}, glm::vec3(3.0f)), 64);
  scene.camera.look_at = {0, 0, 1000};  // look at the horizon, away from everything
  scene.camera.position = {0, 100, 0};
  scene.camera.up = {0, 1, 0};
  scene.environment.radiance = {0.25f, 0.5f, 0.75f};
  const RenderResult r = render_scene(scene);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      for (int c = 0; c < 3; ++c) ASSERT_EQ(r.image.at(x, y, c), scene.environment.radiance[c]);
      for (int c = 3; c < r.image.channel_count(); ++c)
        ASSERT_EQ(r.image.at(x, y, c), 0.0f) << r.image.channels()[std::size_t(c)];
    }
}

TEST(RasterPasses, OnlyPassesWhoseOutputIsReadRun) {
  // No lights: no shadow pass. Two lights: one each, named after the light.
  Scene scene = test::box_over_plane(test::directional("sun", {0, -1, 0}, glm::vec3(1.0f)), 32);
  scene.lights.clear();
  auto names = [](const RenderResult& r) {
    std::vector<std::string> n;
    for (const PassTime& p : r.passes) n.push_back(p.name);
    return n;
  };
  EXPECT_EQ(names(render_scene(scene)), (std::vector<std::string>{"gbuffer", "lighting_setup", "lighting", "readback"}));
  scene.lights = {test::directional("sun", {0, -1, 0}, glm::vec3(1.0f)), test::point("bulb", {0, 4, 0}, glm::vec3(1.0f))};
  EXPECT_EQ(names(render_scene(scene)),
            (std::vector<std::string>{"gbuffer", "shadow.sun", "shadow.bulb", "lighting_setup", "lighting", "readback"}));
}

TEST(RasterChannels, EmptySceneIsAllBackground) {
  Scene scene;
  scene.camera = test::camera({0, 0, 0}, {0, 0, -1}, 16, 16, 45.0f);
  scene.lights.push_back(test::point("bulb", {0, 1, 0}, glm::vec3(1.0f)));
  scene.environment.radiance = glm::vec3(0.5f);
  const RenderResult r = render_scene(scene);
  const int visibility = r.image.channel("visibility.bulb");
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      EXPECT_EQ(r.image.at(x, y, 0), 0.5f);
      EXPECT_EQ(r.image.at(x, y, visibility), 0.0f);
    }
  for (const PassTime& p : r.passes) EXPECT_NE(p.name.rfind("shadow.", 0), 0u) << "nothing to shadow: " << p.name;
}

}  // namespace
}  // namespace duo::raster
