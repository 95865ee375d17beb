// Geometry of the views, on the CPU: the camera's projection agrees with the
// ray tracer's primary rays, and fitted views hold the whole scene.
#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "common/scene/camera.h"
#include "common/util/error.h"
#include "raster/camera_depth.h"
#include "raster/frustum_fit.h"
#include "raster/passes/gbuffer_pass.h"
#include "raster/shaders/raster_shared.h"
#include "raster/shadow/light_view.h"
#include "tests/support/scene_builders.h"

namespace duo::raster {
namespace {

Bounds3 box(glm::vec3 lo, glm::vec3 hi) {
  Bounds3 b;
  b.extend(lo);
  b.extend(hi);
  return b;
}

std::array<glm::vec3, 8> corners(const Bounds3& b) {
  std::array<glm::vec3, 8> c;
  for (int i = 0; i < 8; ++i)
    c[std::size_t(i)] = {(i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z};
  return c;
}

glm::vec3 ndc(const glm::mat4& m, glm::vec3 p) {
  const glm::vec4 c = m * glm::vec4(p, 1.0f);
  return glm::vec3(c) / c.w;
}

TEST(RasterFit, CameraProjectionAgreesWithPrimaryRays) {
  // A point along pixel (x + 0.5, y + 0.5)'s primary ray must project to that
  // pixel centre (GL window x = (ndc + 1)/2 · width, row 0 at the bottom).
  // 1e-3 pixel is float rounding in the matrices.
  const Camera camera = test::camera({1, 2, 3}, {-2, 0.5f, -4}, 160, 100, 38.0f);  // not square
  const Bounds3 bounds = box({-10, -10, -10}, {10, 10, 10});
  const glm::mat4 m = CameraDepth{}.view_projection(camera, bounds);
  for (float px : {0.5f, 17.5f, 80.5f, 159.5f})
    for (float py : {0.5f, 50.5f, 99.5f}) {
      const glm::vec3 p = camera.position + 7.0f * primary_ray_direction(camera, px, py);
      const glm::vec3 n = ndc(m, p);
      EXPECT_NEAR((n.x + 1.0f) * 0.5f * 160.0f, px, 1e-3f);
      EXPECT_NEAR(float(camera.height) - (n.y + 1.0f) * 0.5f * 100.0f, py, 1e-3f);
    }
}

TEST(RasterFit, CameraDepthRangeHoldsTheSceneReversed) {
  // Every corner of the bounds in view lies in reversed depth (0, 1): near
  // maps to 1, far to 0, nothing is clipped.
  const Camera camera = test::camera({0, 0, 20}, {0, 0, 0}, 64, 64, 40.0f);
  const Bounds3 bounds = box({-3, -3, -3}, {3, 3, 3});
  const glm::mat4 m = CameraDepth{}.view_projection(camera, bounds);
  for (glm::vec3 c : corners(bounds)) {
    const glm::vec4 clip = m * glm::vec4(c, 1.0f);
    EXPECT_GT(clip.z / clip.w, 0.0f);
    EXPECT_LT(clip.z / clip.w, 1.0f);
  }
  // Nearer is larger.
  EXPECT_GT(ndc(m, {0, 0, 3}).z, ndc(m, {0, 0, -3}).z);
}

TEST(RasterFit, CameraInsideTheSceneKeepsNearGeometry) {
  // The camera inside the box: near must stay below the nearest visible
  // surface, here 0.5 ahead.
  const Camera camera = test::camera({0, 0, 0}, {0, 0, -1}, 64, 64, 90.0f);
  const Bounds3 bounds = box({-5, -5, -0.5f}, {5, 5, 0.5f});
  const glm::mat4 m = CameraDepth{}.view_projection(camera, bounds);
  const glm::vec4 clip = m * glm::vec4(0, 0, -0.5f, 1.0f);
  EXPECT_LT(clip.z, clip.w) << "the wall 0.5 ahead would be clipped by near";
}

TEST(RasterFit, CameraDepthConventionsMapNearAndFarToTheirEnds) {
  // Explicit planes (raster.near/far): a point on the axis at near lands at
  // window depth 1 reversed and 0 standard, at far 0 and 1; x, y and w do not
  // depend on the convention (every pixel's ray is the same).
  const Camera camera = test::camera({0, 0, 0}, {0, 0, -1}, 64, 64, 60.0f);
  const Bounds3 bounds = box({-1, -1, -1}, {1, 1, 1});
  CameraDepth reversed{.near = 1e-3f, .far = 1e5f};
  CameraDepth standard = reversed;
  standard.reversed_z = false;
  const glm::mat4 r = reversed.view_projection(camera, bounds), s = standard.view_projection(camera, bounds);
  EXPECT_NEAR(ndc(r, {0, 0, -1e-3f}).z, 1.0f, 1e-5f);
  EXPECT_NEAR(ndc(r, {0, 0, -1e5f}).z, 0.0f, 1e-5f);
  EXPECT_NEAR(ndc(s, {0, 0, -1e-3f}).z, 0.0f, 1e-5f);
  EXPECT_NEAR(ndc(s, {0, 0, -1e5f}).z, 1.0f, 1e-5f);
  const glm::vec3 p(0.3f, -0.2f, -2.0f);
  EXPECT_EQ(ndc(r, p).x, ndc(s, p).x);
  EXPECT_EQ(ndc(r, p).y, ndc(s, p).y);
  EXPECT_EQ(reversed.nearer(), GLenum(GL_GREATER));
  EXPECT_EQ(standard.nearer(), GLenum(GL_LESS));
  EXPECT_EQ(standard.far_value(), 1.0f);
}

TEST(RasterFit, CameraDepthSettingsAreChecked) {
  auto read = [](std::initializer_list<std::pair<const char*, nlohmann::json>> entries) {
    Settings settings;
    for (const auto& [k, v] : entries) settings.set(k, v);
    return CameraDepth::read(settings);
  };
  EXPECT_EQ(read({}).to_string(), "float32 reversed, fitted");
  EXPECT_EQ(read({{"raster.depth_format", "unorm24"}, {"raster.reversed_z", false}}).format, DepthFormat::Unorm24);
  EXPECT_THROW(read({{"raster.depth_format", "unorm32"}}), InputError);
  EXPECT_THROW(read({{"raster.near", 1e-3}}), InputError);                      // far missing
  EXPECT_THROW(read({{"raster.near", 10.0}, {"raster.far", 1.0}}), InputError);  // near beyond far
  EXPECT_THROW(read({{"raster.near", -1.0}, {"raster.far", 1.0}}), InputError);
  EXPECT_EQ(read({{"raster.near", 1e-3}, {"raster.far", 1e5}}).near, 1e-3f);
}

TEST(RasterFit, DirectionalViewHoldsTheBox) {
  const Bounds3 bounds = box({-4, 0, -2}, {6, 3, 5});
  for (glm::vec3 direction : {glm::vec3(0, -1, 0), glm::vec3(0.3f, -1, 0.2f), glm::vec3(1, 0, 0)}) {
    const LightView view = fit_light_view(test::directional("sun", direction, glm::vec3(1.0f)), bounds);
    ASSERT_EQ(view.kind, shared::DUO_SHADOW_2D);
    for (glm::vec3 c : corners(bounds)) {
      const glm::vec3 n = ndc(view.view_projection, c);
      EXPECT_LT(glm::max(glm::abs(n.x), glm::max(glm::abs(n.y), glm::abs(n.z))), 1.0f);
    }
    // Depth grows along the light's direction: nearer the light is smaller.
    const glm::vec3 mid = bounds.center();
    EXPECT_LT(ndc(view.view_projection, mid - 0.1f * glm::normalize(direction)).z,
              ndc(view.view_projection, mid).z);
  }
}

TEST(RasterFit, SpotViewCoversItsCone) {
  // A ray on the outer cone, anywhere around the axis, falls inside the map.
  const Bounds3 bounds = box({-10, -10, -10}, {10, 10, 10});
  const Light light = test::spot("spot", {1, 2, 3}, {0, -7, 0}, glm::vec3(1.0f), 20.0f, 50.0f);
  const LightView view = fit_light_view(light, bounds);
  ASSERT_EQ(view.kind, shared::DUO_SHADOW_2D);
  for (float a = 0.0f; a < 6.28f; a += 0.5f) {
    const float r = std::tan(glm::radians(49.9f));
    const glm::vec3 d = glm::normalize(glm::vec3(r * std::cos(a), -1.0f, r * std::sin(a)));
    const glm::vec3 n = ndc(view.view_projection, light.position + 4.0f * d);
    EXPECT_LT(glm::max(glm::abs(n.x), glm::abs(n.y)), 1.0f);
    EXPECT_GT(n.z, -1.0f);
    EXPECT_LT(n.z, 1.0f);
  }
}

TEST(RasterFit, CubeFacesMatchGlFaceSelectionAndTheShaderDepth) {
  // For a direction whose major axis picks face f, face f's matrix puts it
  // inside its square, and the depth shadow_hard_cube recomputes from the
  // major component equals the matrix's (1e-5: float rounding).
  const Bounds3 bounds = box({-10, -10, -10}, {10, 10, 10});
  const Light light = test::point("bulb", {0.5f, 1, -2}, glm::vec3(1.0f));
  const LightView view = fit_light_view(light, bounds);
  ASSERT_EQ(view.kind, shared::DUO_SHADOW_CUBE);
  const float n = view.depth.near, f = view.depth.far;
  for (glm::vec3 d : {glm::vec3(3, 0.5f, -1), glm::vec3(-2, 1, 0.3f), glm::vec3(0.2f, 4, 1), glm::vec3(1, -3, 2),
                      glm::vec3(-1, 0.4f, 5), glm::vec3(0.7f, -2, -6)}) {
    int axis = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(d[i]) > std::abs(d[axis])) axis = i;
    const int face = 2 * axis + (d[axis] < 0.0f ? 1 : 0);
    const glm::vec3 c = ndc(view.faces[std::size_t(face)], light.position + d);
    EXPECT_LT(glm::max(glm::abs(c.x), glm::abs(c.y)), 1.0f) << "face " << face;
    const float m = std::abs(d[axis]);
    const float shader_z = (f + n) / (f - n) - 2.0f * f * n / ((f - n) * m);
    EXPECT_NEAR(c.z, shader_z, 1e-5f) << "face " << face;
  }
}

TEST(RasterFit, CubeFaceOrientationMatchesGlTexCoords) {
  // GL picks (s, t) on the +X face as s = −z/|x|, t = −y/|x| (and so on, per
  // table 8.19), with t = 0 at the face's first row, which rendering puts at
  // window y = 0. So on +X, a direction with −z must land at window x > 0
  // (s > 0.5) and one with −y at window y > 0 ... checked for every face with
  // that table written out.
  const Bounds3 bounds = box({-10, -10, -10}, {10, 10, 10});
  const LightView view = fit_light_view(test::point("bulb", {0, 0, 0}, glm::vec3(1.0f)), bounds);
  struct Face {
    glm::vec3 axis, s_dir, t_dir;  // s = dot(dir, s_dir)/ma, t = dot(dir, t_dir)/ma
  };
  const Face faces[6] = {{{1, 0, 0}, {0, 0, -1}, {0, -1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, -1, 0}},
                         {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}},    {{0, -1, 0}, {1, 0, 0}, {0, 0, -1}},
                         {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}}};
  for (int f = 0; f < 6; ++f) {
    const glm::vec3 d = faces[f].axis + 0.3f * faces[f].s_dir + 0.6f * faces[f].t_dir;
    const glm::vec3 c = ndc(view.faces[std::size_t(f)], d);
    EXPECT_NEAR(c.x, 0.3f, 1e-5f) << "face " << f;  // sc/ma = 0.3 → ndc x 0.3
    EXPECT_NEAR(c.y, 0.6f, 1e-5f) << "face " << f;  // tc/ma = 0.6 → ndc y 0.6
  }
}

TEST(RasterFit, WideSpotUsesACube) {
  const Bounds3 bounds = box({-1, -1, -1}, {1, 1, 1});
  const auto kind = [&](float outer) {
    return fit_light_view(test::spot("s", {0, 3, 0}, {0, -3, 0}, glm::vec3(1.0f), 10.0f, outer), bounds).kind;
  };
  EXPECT_EQ(kind(kMaxSpotHalfAngleDeg), shared::DUO_SHADOW_2D);
  EXPECT_EQ(kind(kMaxSpotHalfAngleDeg + 0.5f), shared::DUO_SHADOW_CUBE);
}

TEST(RasterFit, EmptyBoundsNeedNoShadowMap) {
  EXPECT_EQ(fit_light_view(test::point("bulb", {0, 0, 0}, glm::vec3(1.0f)), Bounds3{}).kind, shared::DUO_SHADOW_NONE);
}

}  // namespace
}  // namespace duo::raster
