// The rasterizer on phong materials, area lights and environments: phong
// surfaces by the shared phong_direct, area lights as a cosine lobe at their
// centre with a cube shadow map, and the environments (background, ambient,
// mirrors).
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "common/scene/area_light.h"
#include "common/scene/environment.h"
#include "common/scene/shapes.h"
#include "common/shading/shading.h"
#include "raster/raster_renderer.h"
#include "tests/support/scene_builders.h"
#include "tests/support/test_output.h"
#include "test_scenes.h"

namespace duo::raster {
namespace {

RenderResult render_scene(const Scene& scene) {
  Settings settings;
  return render(scene, settings);
}

Light panel(const std::string& name, glm::vec3 centre, float half, glm::vec3 radiance) {
  Light l;
  l.name = name;
  l.type = LightType::Area;
  // Wound clockwise seen from above: the Newell normal points down.
  l.corners = {centre + glm::vec3(-half, 0, -half), centre + glm::vec3(half, 0, -half),
               centre + glm::vec3(half, 0, half), centre + glm::vec3(-half, 0, half)};
  l.radiance = radiance;
  return l;
}

// Every ground pixel against `expected(p, wo)`, relative tolerance `rel`.
template <typename Expected>
void expect_ground_matches(const Scene& scene, const Image& image, float rel, Expected expected,
                           const std::string& name) {
  int covered = 0, wrong = 0;
  std::string first;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const std::optional<glm::vec3> p = test::pixel_position(scene, image, x, y);
      if (!p) continue;
      ++covered;
      const glm::vec3 e = expected(*p, glm::normalize(scene.camera.position - *p));
      for (int c = 0; c < 3; ++c)
        if (std::abs(image.at(x, y, c) - e[c]) > rel * e[c] + 1e-6f && wrong++ == 0)
          first = std::to_string(x) + "," + std::to_string(y) + " c" + std::to_string(c) + ": " +
                  std::to_string(image.at(x, y, c)) + " vs " + std::to_string(e[c]);
    }
  EXPECT_EQ(wrong, 0) << "first: " << first;
  EXPECT_GT(covered, image.width() * image.height() / 2);
  test::save_if_failed(image, name);
}

Scene phong_ground(const Light& light) {
  Scene scene;
  scene.camera = test::camera({0, 4, 0}, {0, 0, 0}, 96, 96, 60.0f, {0, 0, -1});
  test::add_mesh(scene, test::ground(glm::vec3(0), 2.0f),
                 test::add_material(scene, test::phong({0.4f, 0.3f, 0.2f}, {0.5f, 0.5f, 0.5f}, 32.0f)), "ground");
  scene.lights.push_back(light);
  scene.environment.radiance = glm::vec3(0.05f, 0.1f, 0.2f);
  return scene;
}

// As the diffuse beauty tests (render_test.cpp): the shader runs the same
// formulas in float, so the difference is the point reconstructed from depth
// (~1e-6 relative); the exponent-32 lobe amplifies a change of n·h by 32, and
// the view vector adds its own rounding: 1e-3 relative holds with margin.
TEST(RasterPhong, PlaneMatchesSharedFormula) {
  for (const Light& light : {test::point("bulb", {0.6f, 1.5f, -0.3f}, glm::vec3(4.0f)),
                             test::directional("sun", {0.3f, -1.0f, 0.2f}, glm::vec3(2.0f))}) {
    SCOPED_TRACE(light.name);
    const Scene scene = phong_ground(light);
    const Material& m = scene.materials[0];
    const shading::LightParams params = shading::light_params(light);
    const glm::vec3 ambient = environment_mean_radiance(scene.environment);
    const RenderResult r = render_scene(scene);
    expect_ground_matches(scene, r.image, 1e-3f, [&](glm::vec3 p, glm::vec3 wo) {
      return shading::phong_direct(m.albedo, m.specular, m.exponent, glm::vec3(0, 1, 0), wo,
                                   shading::sample_light(params, p), 1.0f) +
             shading::phong_ambient(m.albedo, m.specular, ambient);
    }, "phong_" + light.name);
  }
}

// The box over the plane under a 1 × 1 panel up and to the side: the light is
// the cosine lobe at the panel's centre, its shadow the point light's cube map
// there, judged as every other light's (compare_visibility, from the centre).
TEST(RasterAreaLight, LightsAsACosineLobeAndShadowsFromItsCentre) {
  const Light light = panel("panel", {-2.5f, 6.0f, 0.3f}, 0.5f, glm::vec3(40.0f));
  const Scene scene = test::box_over_plane(light);
  const RenderResult r = render_scene(scene);
  test::maybe_write(r.image, "area_light");
  const test::VisibilityComparison c = test::compare_visibility(scene, r.image, 0, 1);
  SCOPED_TRACE(c.to_string());
  EXPECT_GT(c.compared, scene.camera.width * scene.camera.height / 3);
  EXPECT_GE(c.occluded, 300);
  EXPECT_EQ(c.wrongly_shadowed, 0);
  EXPECT_EQ(c.wrongly_lit, 0);

  // Lit ground pixels: lambert_direct of the area sample plus the ambient.
  const shading::LightParams params = shading::light_params(scene.lights[0]);  // as summarized from its quad
  const int vis = r.image.channel("visibility.panel");
  int lit = 0, wrong = 0;
  for (int y = 0; y < r.image.height(); ++y)
    for (int x = 0; x < r.image.width(); ++x) {
      const std::optional<glm::vec3> p = test::pixel_position(scene, r.image, x, y);
      if (!p || std::abs(p->y) > 1e-3f || r.image.at(x, y, vis) < 1.0f) continue;
      ++lit;
      const glm::vec3 e = shading::lambert_direct(glm::vec3(0.8f), {0, 1, 0}, shading::sample_light(params, *p), 1.0f) +
                          shading::lambert_ambient(glm::vec3(0.8f), scene.environment.radiance);
      if (std::abs(r.image.at(x, y, 0) - e.x) > 1e-4f * e.x) ++wrong;
    }
  EXPECT_GT(lit, 1000);
  EXPECT_EQ(wrong, 0);
  test::save_if_failed(r.image, "area_light");
}

// Background pixels show the environment along their primary ray; a mirror
// floor shows it along the reflected ray; the diffuse ambient is the mean.
void expect_environment(const Environment& environment, float rel, const std::string& name) {
  Scene scene;
  scene.camera = test::camera({0, 1, 3}, {0, 0.6f, 0}, 64, 48, 70.0f);
  test::add_mesh(scene, test::ground(glm::vec3(0), 1.0f), test::add_material(scene, test::mirror(glm::vec3(0.9f))),
                 "mirror");
  test::add_mesh(scene, test::translated(make_box(glm::vec3(0.3f)), {1.2f, 0.15f, 0}),
                 test::add_material(scene, test::diffuse(glm::vec3(0.5f))), "box");
  scene.environment = environment;
  const RenderResult r = render_scene(scene);
  const Image& image = r.image;
  const int id = image.channel("objectid");
  const glm::vec3 mean = environment_mean_radiance(environment);
  int background = 0, mirrored = 0, wrong = 0;
  std::string first;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const glm::vec3 ray = primary_ray_direction(scene.camera, float(x) + 0.5f, float(y) + 0.5f);
      const int object = int(image.at(x, y, id) + 0.5f);
      glm::vec3 e;
      if (object == 0) {
        ++background;
        e = environment_radiance(environment, ray);
      } else if (object == 1) {
        ++mirrored;
        e = 0.9f * environment_radiance(environment, glm::reflect(ray, glm::vec3(0, 1, 0)));
      } else {
        e = 0.5f * mean;  // no lights: ambient only (the box's faces all see the mean)
      }
      for (int c = 0; c < 3; ++c)
        if (std::abs(image.at(x, y, c) - e[c]) > rel * e[c] + 1e-4f && wrong++ == 0)
          first = std::to_string(x) + "," + std::to_string(y) + " object " + std::to_string(object) + " c" +
                  std::to_string(c) + ": " + std::to_string(image.at(x, y, c)) + " vs " + std::to_string(e[c]);
    }
  EXPECT_GT(background, 100);
  EXPECT_GT(mirrored, 100);
  EXPECT_EQ(wrong, 0) << "first: " << first;
  test::save_if_failed(image, name);
}

// The sky is evaluated by the same shared function in both: float rounding
// of the ray (~1e-6) through the sun's exp(2000·…) glow: 1e-3 relative.
TEST(RasterEnvironment, SkyBackgroundMirrorAndAmbient) {
  Environment sky;
  sky.type = EnvironmentType::Sky;
  sky.sun_direction = glm::normalize(glm::vec3(0.2f, 0.3f, -1.0f));
  expect_environment(sky, 1e-3f, "env_sky");
}

// An equirect map filtered by the texture unit: llvmpipe interpolates with
// 8-bit weights, so a lookup may differ from the C++ bilinear by 1/256 of the
// difference between neighbouring texels; the smooth map keeps that under 1 %.
TEST(RasterEnvironment, EquirectBackgroundMirrorAndAmbient) {
  Image map(32, 16, {"R", "G", "B"});
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) {
      map.at(x, y, 0) = 1.0f + 0.5f * std::sin(2.0f * 3.14159265f * float(x) / 32.0f);
      map.at(x, y, 1) = 0.2f + float(y) / 16.0f;
      map.at(x, y, 2) = 0.5f;
    }
  Environment e;
  e.type = EnvironmentType::Equirect;
  e.equirect = std::make_shared<Image>(std::move(map));
  e.rotation_deg = 30.0f;
  e.scale = 2.0f;
  expect_environment(e, 1e-2f, "env_equirect");
}

}  // namespace
}  // namespace duo::raster
