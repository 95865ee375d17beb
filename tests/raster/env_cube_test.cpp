// The environment's cube map (reflection.technique=cube_static): the
// equirect → cube → equirect round trip keeps the solid-angle-weighted sum,
// the face convention is GL's, and a mirror reading the cube sees what the
// analytic environment lookup sees.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "raster/raster_renderer.h"
#include "raster/reflection/env_cube.h"
#include "tests/support/scene_builders.h"

namespace duo {
namespace {

// A 128 × 64 map with smooth variation, a hard-edged band and one bright
// texel (a small sun), so filtering that loses or double-counts solid angle shows.
Environment test_equirect() {
  auto map = std::make_shared<Image>(128, 64, std::vector<std::string>{"R", "G", "B"});
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 128; ++x) {
      map->at(x, y, 0) = 0.5f + 0.4f * std::sin(0.1f * float(x)) + (y > 40 && y < 46 ? 2.0f : 0.0f);
      map->at(x, y, 1) = 0.2f + 0.01f * float(y);
      map->at(x, y, 2) = (x == 20 && y == 10) ? 400.0f : 0.3f;
    }
  Environment e;
  e.type = EnvironmentType::Equirect;
  e.equirect = map;
  e.rotation_deg = 30.0f;
  e.scale = 1.5f;
  return e;
}

TEST(EnvCube, FaceConventionRoundTripsDirections) {
  for (int face = 0; face < 6; ++face)
    for (float s : {0.1f, 0.5f, 0.8f})
      for (float t : {0.2f, 0.6f}) {
        float s2 = 0, t2 = 0;
        ASSERT_EQ(raster::cube_face(raster::cube_direction(face, s, t), s2, t2), face);
        EXPECT_NEAR(s2, s, 1e-6f);
        EXPECT_NEAR(t2, t, 1e-6f);
      }
  // GL's table 8.19: +X at (s, t) = (1, 0.5) heads towards −z; +Y at t = 1 towards +z.
  EXPECT_LT(raster::cube_direction(0, 1.0f, 0.5f).z, 0.0f);
  EXPECT_GT(raster::cube_direction(2, 0.5f, 1.0f).z, 0.0f);
}

// The texels' solid angles tile the sphere: 4π within float rounding.
TEST(EnvCube, TexelSolidAnglesSumToTheSphere) {
  double sum = 0.0;
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) sum += 6.0 * raster::cube_texel_solid_angle(16, i, j);
  EXPECT_NEAR(sum, 4.0 * M_PI, 1e-9);
}

// Measured: cube (64 texels, 4×4 subsamples) vs map energy −0.04 %, 0.00 %,
// +0.17 % in R, G, B; back to a 128 × 64 map (4×4 subsamples) −0.11 %,
// 0.00 %, −0.20 % (the band's edges and the bright texel, ~0.6 % of the
// blue energy, are caught by whole subsamples). Bound: the issue's 0.5 %.
TEST(EnvCube, EquirectToCubeRoundTripPreservesEnergy) {
  const Environment environment = test_equirect();
  Image scaled = *environment.equirect;  // the map as the cube sees it: × scale (rotation keeps energy)
  for (float& v : scaled.data()) v *= environment.scale;
  const glm::dvec3 map = raster::equirect_energy(scaled);
  const raster::CubeImage cube = raster::environment_to_cube(environment, 64, 4);
  const glm::dvec3 in_cube = raster::cube_energy(cube);
  const glm::dvec3 back = raster::equirect_energy(raster::cube_to_equirect(cube, 128, 64, 4));
  for (int c = 0; c < 3; ++c) {
    std::printf("channel %d: map %.5f cube %+.4f %% back %+.4f %%\n", c, map[c], 100.0 * (in_cube[c] / map[c] - 1.0),
                100.0 * (back[c] / map[c] - 1.0));
    EXPECT_NEAR(in_cube[c] / map[c], 1.0, 0.005) << "channel " << c;
    EXPECT_NEAR(back[c] / map[c], 1.0, 0.005) << "channel " << c;
  }
}

// A mirror under the sky: the cube (256 texels) against the analytic lookup.
// Measured (48 × 48, 912 sphere pixels): reflection RMSE 0.0103 against
// reflected values ~0.5, almost all of it at the sun (radiance 50 in a
// 1.8° disc, blurred over 256-texel faces). Bound 0.02: a wrong face
// orientation or a flipped axis gives errors of the sky's own contrast, ~0.3.
TEST(EnvCube, MirrorReadsTheSameSkyThroughTheCube) {
  Scene scene;
  test::add_mesh(scene, make_sphere(1.0f, 3), test::add_material(scene, test::mirror(glm::vec3(0.9f))), "ball");
  scene.environment.type = EnvironmentType::Sky;
  scene.environment.sun_direction = glm::normalize(glm::vec3(0.3f, 0.5f, 0.4f));
  scene.camera = test::camera({0, 0.5f, 3.5f}, {0, 0, 0}, 48, 48, 45.0f);
  auto render = [&](const char* technique) {
    Settings s;
    s.set("reflection.technique", technique);
    const RenderResult result = raster::render(scene, s);
    for (const PassTime& p : result.passes)
      if (p.name.rfind("reflection", 0) == 0) std::printf("  %s %s %.2f ms\n", technique, p.name.c_str(), p.ms);
    return result.image;
  };
  const Image analytic = render("environment"), cube = render("cube_static");
  const int r = analytic.channel("reflection.R");
  ASSERT_EQ(cube.channel("reflection.R"), r);
  double sum = 0.0;
  int n = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x)
      for (int c = 0; c < 3; ++c) {
        const double d = cube.at(x, y, r + c) - analytic.at(x, y, r + c);
        sum += d * d;
        n += analytic.at(x, y, analytic.channel("objectid")) == 1.0f;
      }
  const double rmse = std::sqrt(sum / double(n));
  std::printf("cube_static vs environment on the sky: %d px, reflection RMSE %.4g\n", n / 3, rmse);
  ASSERT_GT(n / 3, 500);
  EXPECT_LT(rmse, 0.02);
}

}  // namespace
}  // namespace duo
