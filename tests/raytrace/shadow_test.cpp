// Hard shadows of a box floating above a plane, for each kind of light, checked
// pixel by pixel against an analytic segment/box test.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "common/shading/shading.h"
#include "tests/support/scene_builders.h"
#include "tests/support/test_output.h"
#include "test_scene.h"

namespace duo::test {
namespace {

struct ShadowCase {
  const char* name;
  Light light;
};

class RaytraceShadow : public ::testing::TestWithParam<ShadowCase> {};

TEST_P(RaytraceShadow, BoxShadowsExactlyThePlanePointsItHidesFromTheLight) {
  Scene scene;
  scene.camera = camera({0, 9, 9}, {0, 0, 0}, 128, 128);
  scene.environment.radiance = glm::vec3(0.05f);
  const std::uint32_t white = add_material(scene, diffuse(glm::vec3(0.7f)));
  const std::uint32_t plane = add_mesh(scene, ground({0, 0, 0}, 30.0f), white, "plane");
  const TriangleMesh box_mesh = translated(make_box({2, 1, 2}), {0, 2.5f, 0});  // floats: bottom at y = 2
  const Bounds3 box = box_mesh.bounds();
  add_mesh(scene, box_mesh, white, "box");
  scene.lights.push_back(GetParam().light);
  const Light& light = scene.lights[0];
  const Image image = render(scene).image;
  const glm::vec3 ambient = shading::lambert_ambient(scene.materials[white].albedo, scene.environment.radiance);

  // Pixels whose plane point's segment to the light passes through the box shrunk
  // by `margin` must be shadowed; those missing the box grown by it, lit. Pixels
  // in between are skipped: there the outcome depends on float rounding at the
  // silhouette. 0.01 units is a tenth of a pixel's footprint (~0.1 units here).
  const float margin = 0.01f;
  int shadowed = 0, lit = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      if (value(image, x, y, "objectid") != float(plane)) continue;
      const glm::vec3 d = pixel_direction(scene.camera, x, y);
      const glm::vec3 q = scene.camera.position + *ray_plane(scene.camera.position, d, {0, 1, 0}, {0, 0, 0}) * d;
      glm::vec3 wi = -light.direction;
      float tmax = std::numeric_limits<float>::infinity();
      if (light.type != LightType::Directional) {
        wi = glm::normalize(light.position - q);
        tmax = glm::length(light.position - q);
      }
      const float v = value(image, x, y, "visibility." + light.name);
      if (!shading::light_reaches({0, 1, 0}, shading::sample_light(shading::light_params(light), q))) {
        ASSERT_EQ(v, 0.0f) << "(" << x << ", " << y << ") is outside the light's cone";
        continue;
      }
      if (segment_hits_box(q, wi, tmax, grown(box, -margin))) {
        ++shadowed;
        ASSERT_EQ(v, 0.0f) << "(" << x << ", " << y << ") should be in the box's shadow";
        for (int k = 0; k < 3; ++k) ASSERT_FLOAT_EQ(beauty(image, x, y)[k], ambient[k]) << "shadow = ambient only";
      } else if (!segment_hits_box(q, wi, tmax, grown(box, margin))) {
        ++lit;
        ASSERT_EQ(v, 1.0f) << "(" << x << ", " << y << ") should be lit";
      }
    }
  // Not vacuous: the shadow covers a few hundred pixels, and most of the plane is lit.
  EXPECT_GT(shadowed, 200);
  EXPECT_GT(lit, 5000);
  save_if_failed(image, std::string("raytrace_shadow_") + GetParam().name);
}

INSTANTIATE_TEST_SUITE_P(
    Lights, RaytraceShadow,
    ::testing::Values(ShadowCase{"directional", directional("sun", {0.3f, -1, 0.2f}, glm::vec3(2))},
                      ShadowCase{"spot", spot("spot", {1, 8, 0.5f}, {-0.1f, -1, -0.05f}, glm::vec3(50), 30, 50)},
                      ShadowCase{"point", point("bulb", {-1, 7, 1}, glm::vec3(50))}),
    [](const ::testing::TestParamInfo<ShadowCase>& p) { return std::string(p.param.name); });

TEST(RaytraceShadowRay, EndsShortOfALightThatSitsOnASurface) {
  // A point light exactly on a ceiling (a lamp's fitting): rays from the floor
  // end at (1 - 1e-4)·distance, so the ceiling under the light does not shadow it.
  Scene scene;
  scene.camera = camera({0, 2, 6}, {0, 0, 0}, 64, 64);
  const std::uint32_t white = add_material(scene, diffuse(glm::vec3(0.7f)));
  const std::uint32_t floor = add_mesh(scene, ground({0, 0, 0}, 20.0f), white, "floor");
  TriangleMesh ceiling = ground({0, 4, 0}, 20.0f);
  for (glm::vec3& n : ceiling.normals) n = -n;
  add_mesh(scene, ceiling, white, "ceiling");
  scene.lights.push_back(point("lamp", {0.3f, 4.0f, -0.2f}, glm::vec3(10)));
  const Image image = render(scene).image;
  int floor_pixels = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      if (value(image, x, y, "objectid") == float(floor)) {
        ++floor_pixels;
        ASSERT_EQ(value(image, x, y, "visibility.lamp"), 1.0f) << "(" << x << ", " << y << ")";
      }
  EXPECT_GT(floor_pixels, 1000);
}

}  // namespace
}  // namespace duo::test
