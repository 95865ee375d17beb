// The beauty follows the shared shading contract (common/shading/shading.h)
// term by term, on scenes whose answer is known.
#include <cmath>

#include <gtest/gtest.h>

#include "common/shading/shading.h"
#include "tests/support/scene_builders.h"
#include "tests/support/test_output.h"
#include "test_scene.h"

namespace duo::test {
namespace {

void expect_near_relative(glm::vec3 actual, glm::vec3 expected, float relative, float absolute, const char* what,
                          int x, int y) {
  for (int k = 0; k < 3; ++k)
    ASSERT_NEAR(actual[k], expected[k], absolute + relative * std::fabs(expected[k]))
        << what << " channel " << k << " at pixel (" << x << ", " << y << ")";
}

// A large plane seen from above, lit by `light`, under a coloured environment.
Scene lit_plane(const Light& light) {
  Scene scene;
  scene.camera = camera({0, 6, 6}, {0, 0, 0}, 96, 64);
  scene.environment.radiance = {0.1f, 0.2f, 0.3f};
  add_mesh(scene, ground({0, 0, 0}, 100.0f), add_material(scene, diffuse({0.5f, 0.6f, 0.7f})), "plane");
  scene.lights.push_back(light);
  return scene;
}

// Every pixel sees the plane (the view's top edge is 22.5° below the horizon and the
// plane reaches 100 units); its value is ambient + lambert_direct at the plane point.
void expect_plane_matches_formula(const Scene& scene, float relative) {
  const Image image = render(scene).image;
  const shading::LightParams light = shading::light_params(scene.lights[0]);
  const glm::vec3 albedo = scene.materials[0].albedo, n(0, 1, 0);
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      ASSERT_EQ(value(image, x, y, "objectid"), 1.0f) << "pixel (" << x << ", " << y << ") missed the plane";
      const glm::vec3 d = pixel_direction(scene.camera, x, y);
      const glm::vec3 p = scene.camera.position + *ray_plane(scene.camera.position, d, n, {0, 0, 0}) * d;
      const shading::LightSample sample = shading::sample_light(light, p);
      glm::vec3 expected = shading::lambert_ambient(albedo, scene.environment.radiance);
      expected += shading::lambert_direct(albedo, n, sample, 1.0f);
      expect_near_relative(beauty(image, x, y), expected, relative, 1e-7f, "beauty", x, y);
      // Nothing occludes the plane: visible wherever the light can arrive at all.
      ASSERT_EQ(value(image, x, y, "visibility." + scene.lights[0].name),
                shading::light_reaches(n, sample) ? 1.0f : 0.0f);
    }
  save_if_failed(image,
                 std::string("raytrace_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
}

TEST(RaytraceShading, PlaneUnderDirectionalLightIsTheShadingFormula) {
  // Tolerance 1e-6 relative: the renderer evaluates the very same C++ functions on
  // the very same inputs (a directional light does not depend on the point, and the
  // axis-aligned quad's interpolated normal normalizes to exactly (0, 1, 0)); only
  // a compiler's different contraction of a*b+c could move the last bit.
  expect_plane_matches_formula(lit_plane(directional("sun", {-1, -2, -0.5f}, {3, 2, 1})), 1e-6f);
}

TEST(RaytraceShading, PlaneUnderPointAndSpotLightsIsTheShadingFormula) {
  // Tolerance 1e-4 relative: here the test's point comes from an analytic
  // ray-plane intersection in double and the renderer's from Embree's
  // barycentrics; they differ by float rounding (~1e-6 relative, entering as
  // 1/d² and the spot's smoothstep). A wrong falloff, cone or cosine is off by far more.
  expect_plane_matches_formula(lit_plane(point("bulb", {1, 3, -1}, {20, 15, 10})), 1e-4f);
  expect_plane_matches_formula(lit_plane(spot("spot", {0, 4, 0}, {0.2f, -1, -0.1f}, {40, 30, 20}, 20, 40)), 1e-4f);
}

// A sphere of the given material under a uniform environment, no lights.
Image furnace(const Material& material, glm::vec3 environment) {
  Scene scene;
  scene.camera = camera({0, 0, 4}, {0, 0, 0}, 64, 64);
  scene.environment.radiance = environment;
  add_mesh(scene, make_sphere(1.0f, 3), add_material(scene, material), "sphere");
  return render(scene).image;
}

// Every sphere pixel equals `expected`, every background pixel the environment;
// returns the number of sphere pixels.
int expect_uniform(const Image& image, glm::vec3 expected, glm::vec3 environment) {
  int sphere = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const bool hit = value(image, x, y, "objectid") == 1.0f;
      sphere += hit;
      const glm::vec3 want = hit ? expected : environment;
      for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(beauty(image, x, y)[k], want[k]) << "(" << x << ", " << y << ")";
    }
  return sphere;
}

TEST(RaytraceShading, FurnaceDiffuseSphereReflectsAlbedoTimesEnvironment) {
  // Tolerance 4 ulps (EXPECT_FLOAT_EQ): the identity is one float product, ρ·L.
  const glm::vec3 env(2.0f, 1.0f, 0.5f), rho(0.3f, 0.5f, 0.9f);
  Image image = furnace(diffuse(rho), env);
  EXPECT_GT(expect_uniform(image, rho * env, env), 500);  // the sphere covers ~20 % of 64²
  // Albedo 1 is the furnace proper: the sphere disappears into the environment.
  EXPECT_GT(expect_uniform(furnace(diffuse(glm::vec3(1.0f)), env), env, env), 500);
  save_if_failed(image, "raytrace_furnace");
}

TEST(RaytraceShading, MirrorReflectsTheEnvironmentAndIgnoresLights) {
  const glm::vec3 env(0.5f, 1.0f, 2.0f), reflectance(0.9f, 0.8f, 0.7f);
  Scene scene;
  scene.camera = camera({0, 0, 4}, {0, 0, 0}, 32, 32);
  scene.environment.radiance = env;
  add_mesh(scene, make_sphere(1.0f, 3), add_material(scene, mirror(reflectance)), "ball");
  scene.lights.push_back(directional("sun", {0, 0, -1}, {100, 100, 100}));
  const Image image = render(scene).image;
  EXPECT_GT(expect_uniform(image, reflectance * env, env), 100);
  // The albedo channel carries the reflectance.
  EXPECT_FLOAT_EQ(value(image, 16, 16, "albedo.G"), reflectance.g);
}

TEST(RaytraceShading, EmitterShowsItsRadianceAndZeroAlbedo) {
  const glm::vec3 env(0.1f), radiance(17, 12, 4);
  Scene scene;
  scene.camera = camera({0, 0, 4}, {0, 0, 0}, 32, 32);
  scene.environment.radiance = env;
  add_emitter(scene, make_box(glm::vec3(1)), radiance, "lamp");
  scene.lights.push_back(point("bulb", {0, 0, 3}, {100, 100, 100}));
  const Image image = render(scene).image;
  // Exact: the radiance is copied; neither lights nor the environment add to it.
  EXPECT_GT(expect_uniform(image, radiance, env), 50);
  for (const char* c : {"albedo.R", "albedo.G", "albedo.B"}) EXPECT_EQ(value(image, 16, 16, c), 0.0f);
  EXPECT_EQ(value(image, 16, 16, "visibility.bulb"), 1.0f);  // visibility is traced for every visible point
}

TEST(RaytraceShading, LightBehindTheSurfaceAddsNothingAndReadsZero) {
  // The shared rule (shading::light_reaches): a surface facing away from the light
  // is in its own shadow, so visibility is 0 and no shadow ray is traced.
  Scene scene = lit_plane(directional("under", {0.3f, 1, 0}, {5, 5, 5}));
  const RenderResult result = render(scene);
  const Image& image = result.image;
  const glm::vec3 ambient = shading::lambert_ambient(scene.materials[0].albedo, scene.environment.radiance);
  for (int y = 0; y < image.height(); y += 7)
    for (int x = 0; x < image.width(); x += 7) {
      for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(beauty(image, x, y)[k], ambient[k]);
      EXPECT_EQ(value(image, x, y, "visibility.under"), 0.0f);
    }
  EXPECT_EQ(result.image.metadata.at("raytrace.shadow_rays"), "0");
}

}  // namespace
}  // namespace duo::test
