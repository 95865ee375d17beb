// Cascaded shadow maps, on the CPU: the practical split scheme, every slice
// inside its cascade's map, whole-texel snapping, and the shader's cascade
// selection (compiled from the same GLSL).
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "common/util/error.h"
#include "raster/shadow/cascades.h"
#include "raster/shaders/raster_shared.h"
#include "tests/support/scene_builders.h"

namespace duo::raster {
namespace {


glm::vec3 ndc(const glm::mat4& m, glm::vec3 p) {
  const glm::vec4 c = m * glm::vec4(p, 1.0f);
  return glm::vec3(c) / c.w;
}

// The eight corners of the camera frustum between view depths near and far.
std::array<glm::vec3, 8> slice_corners(const Camera& camera, float near, float far) {
  const CameraFrame frame = camera_frame(camera);
  const float tan_y = std::tan(glm::radians(camera.vfov_deg) * 0.5f), tan_x = tan_y * camera.aspect();
  std::array<glm::vec3, 8> c;
  for (int i = 0; i < 8; ++i) {
    const float d = (i & 4) ? far : near;
    c[std::size_t(i)] = camera.position + d * (frame.forward + ((i & 1) ? tan_x : -tan_x) * frame.right +
                                               ((i & 2) ? tan_y : -tan_y) * frame.up);
  }
  return c;
}

// A 200 × 200 ground with some height, seen from a person's height at a
// shallow angle: the configuration cascades are for.
const Bounds3 kScene{{-100, 0, -100}, {100, 20, 100}};
Camera walker() { return test::camera({-60, 2, -50}, {40, 0, 30}, 320, 180, 60.0f); }
const glm::vec3 kSun = {0.4f, -1.0f, 0.3f};

CascadeOptions options(int count, CascadeFit fit, bool snap, float lambda = 0.5f) {
  CascadeOptions o;
  o.count = count;
  o.fit = fit;
  o.snap = snap;
  o.lambda = lambda;
  return o;
}

TEST(RasterCascades, SplitsRiseFromNearToFar) {
  for (int count = 1; count <= 4; ++count)
    for (float lambda : {0.0f, 0.3f, 0.5f, 1.0f}) {
      const std::vector<float> s = cascade_splits(0.5f, 400.0f, count, lambda);
      ASSERT_EQ(s.size(), std::size_t(count) + 1);
      EXPECT_EQ(s.front(), 0.5f);
      EXPECT_EQ(s.back(), 400.0f);
      for (std::size_t i = 1; i < s.size(); ++i) EXPECT_LT(s[i - 1], s[i]) << "count " << count << " lambda " << lambda;
    }
}

TEST(RasterCascades, LambdaZeroIsUniformAndOneLogarithmic) {
  // The scheme multiplies the other term by exactly 0, so each end is the pure
  // formula; 4 ulps (EXPECT_FLOAT_EQ) allow for a compiler that fuses the
  // multiply-adds differently from this test's.
  const float n = 0.5f, f = 400.0f;
  const std::vector<float> uniform = cascade_splits(n, f, 4, 0.0f), logarithmic = cascade_splits(n, f, 4, 1.0f);
  for (int i = 0; i <= 4; ++i) {
    EXPECT_FLOAT_EQ(uniform[std::size_t(i)], n + (f - n) * float(i) / 4.0f) << i;
    EXPECT_FLOAT_EQ(logarithmic[std::size_t(i)], n * std::pow(f / n, float(i) / 4.0f)) << i;
  }
  // Logarithmic splits have a constant ratio: 800^(1/4) ≈ 5.32.
  EXPECT_FLOAT_EQ(logarithmic[2] / logarithmic[1], logarithmic[3] / logarithmic[2]);
}

TEST(RasterCascades, DepthRangeCoversTheSceneInView) {
  const Camera camera = walker();
  const DepthRange range = cascade_depth_range(camera, kScene);
  EXPECT_GT(range.near, 0.0f);
  // The farthest corner along the view axis, as frustum_fit's 1 % margin.
  float farthest = 0.0f;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 c = {(i & 1) ? 100.0f : -100.0f, (i & 2) ? 20.0f : 0.0f, (i & 4) ? 100.0f : -100.0f};
    farthest = std::max(farthest, view_depth(camera, c));
  }
  EXPECT_GE(range.far, farthest);
  // The camera is inside the box: near is the floor of far/1000.
  EXPECT_NEAR(range.near, range.far * 1e-3f, range.far * 1e-6f);
}

// Points spread through the camera frustum between view depths near and far:
// 5 × 5 × 5 steps from corner to corner.
std::vector<glm::vec3> slice_points(const Camera& camera, float near, float far) {
  const CameraFrame frame = camera_frame(camera);
  const float tan_y = std::tan(glm::radians(camera.vfov_deg) * 0.5f), tan_x = tan_y * camera.aspect();
  std::vector<glm::vec3> points;
  for (int k = 0; k <= 4; ++k)
    for (int j = 0; j <= 4; ++j)
      for (int i = 0; i <= 4; ++i) {
        const float d = near + (far - near) * float(k) / 4.0f;
        const float sx = float(i) / 2.0f - 1.0f, sy = float(j) / 2.0f - 1.0f;
        points.push_back(camera.position + d * (frame.forward + sx * tan_x * frame.right + sy * tan_y * frame.up));
      }
  return points;
}

bool inside(const Bounds3& b, glm::vec3 p) {
  return glm::all(glm::greaterThanEqual(p, b.min)) && glm::all(glm::lessThanEqual(p, b.max));
}

const Camera kCameras[] = {walker(), test::camera({0, 150, -250}, {0, 0, 0}, 256, 256, 40.0f),
                           test::camera({30, 5, 30}, {-50, 10, -20}, 100, 300, 80.0f)};

TEST(RasterCascades, EverySliceLiesInsideItsCascadeAndEveryCasterInFrontOfIt) {
  // Each window is clipped to the scene, so what must lie inside it is the
  // part of the slice inside the scene's bounds (where anything receives).
  // 1e-5 of NDC is float rounding in the matrices.
  for (const Camera& camera : kCameras)
    for (glm::vec3 sun : {kSun, glm::vec3(0, -1, 0), glm::vec3(1, -0.2f, 0)})
      for (CascadeFit fit : {CascadeFit::Sphere, CascadeFit::Box})
        for (bool snap : {false, true})
          for (int count = 1; count <= 4; ++count) {
            const Cascades cascades = fit_cascades(camera, sun, kScene, options(count, fit, snap), 1024);
            ASSERT_EQ(cascades.cascades.size(), std::size_t(count));
            int checked = 0;
            for (const Cascade& c : cascades.cascades) {
              ASSERT_EQ(c.view.kind, shared::DUO_SHADOW_2D);
              std::vector<glm::vec3> points = slice_points(camera, c.near, c.far);
              for (glm::vec3 corner : slice_corners(camera, c.near, c.far)) points.push_back(corner);
              for (glm::vec3 point : points) {
                if (!inside(kScene, point)) continue;
                ++checked;
                const glm::vec3 p = ndc(c.view.view_projection, point);
                EXPECT_LE(std::abs(p.x), 1.0f + 1e-5f) << count << " cascades, fit " << int(fit) << " snap " << snap;
                EXPECT_LE(std::abs(p.y), 1.0f + 1e-5f) << count << " cascades, fit " << int(fit) << " snap " << snap;
                EXPECT_LE(std::abs(p.z), 1.0f + 1e-5f);
              }
              // No caster of the scene lies between the light and the near plane.
              for (int i = 0; i < 8; ++i) {
                const glm::vec3 corner = {(i & 1) ? 100.0f : -100.0f, (i & 2) ? 20.0f : 0.0f,
                                          (i & 4) ? 100.0f : -100.0f};
                EXPECT_GE(ndc(c.view.view_projection, corner).z, -1.0f);
              }
            }
            EXPECT_GT(checked, 0) << count << " cascades: the slices must reach into the scene";
          }
}

TEST(RasterCascades, DepthRangeEndsAtTheFarthestSceneDepthInView) {
  // Looking along a wall of the box with a narrow field of view: its
  // farthest corner (100, ·, 100) is far off to the side, and the farthest
  // depth in view is on the face x = 100, near z = 20.
  const Camera camera = test::camera({0, 10, 0}, {1, 10, 0.2f}, 100, 100, 20.0f);
  const DepthRange range = cascade_depth_range(camera, kScene);
  float corner_far = 0.0f;
  for (int i = 0; i < 8; ++i)
    corner_far = std::max(corner_far, view_depth(camera, {(i & 1) ? 100.0f : -100.0f, (i & 2) ? 20.0f : 0.0f,
                                                          (i & 4) ? 100.0f : -100.0f}));
  EXPECT_LT(range.far, 0.95f * corner_far);
  // Still every point of the scene in view: the 5 × 5 × 5 grid up to the corner's depth.
  float in_view = 0.0f;
  for (glm::vec3 p : slice_points(camera, 1.0f, corner_far))
    if (inside(kScene, p)) in_view = std::max(in_view, view_depth(camera, p));
  EXPECT_GT(in_view, 0.0f);
  EXPECT_GE(range.far, in_view);
}

TEST(RasterCascades, EveryCascadeHasTheSingleMapsDepthRange) {
  // Biases in depth steps (the receiver-plane epsilon, constant depth bias,
  // polygon-offset units) then mean the same world distance in every
  // cascade as in the single map: a near cascade's shorter range made
  // receiver-plane acne 2× worse on scenes/acne-grazing.json.
  Light sun;
  sun.direction = glm::normalize(kSun);
  const LightView single = fit_light_view(sun, kScene);
  for (const Cascade& c : fit_cascades(walker(), kSun, kScene, options(4, CascadeFit::Sphere, true), 1024).cascades) {
    EXPECT_NEAR(c.view.depth.near, single.depth.near, 1e-3f);
    EXPECT_NEAR(c.view.depth.far, single.depth.far, 1e-3f);
  }
}

TEST(RasterCascades, WindowsNeverExceedTheSceneByMoreThanATexel) {
  // In a cascade's NDC the map is [−1, 1]² and a texel 2/resolution; the
  // scene's light-space rectangle is its box corners' extent there. 1e-4 of
  // NDC is float rounding of coordinates ~100 through the matrices.
  const int resolution = 1024;
  const float texel = 2.0f / float(resolution);
  for (const Camera& camera : kCameras)
    for (glm::vec3 sun : {kSun, glm::vec3(0, -1, 0), glm::vec3(1, -0.2f, 0)})
      for (CascadeFit fit : {CascadeFit::Sphere, CascadeFit::Box})
        for (bool snap : {false, true})
          for (int count = 2; count <= 4; ++count)
            for (const Cascade& c : fit_cascades(camera, sun, kScene, options(count, fit, snap), resolution).cascades) {
              glm::vec2 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
              for (int i = 0; i < 8; ++i) {
                const glm::vec3 p = ndc(c.view.view_projection, {(i & 1) ? 100.0f : -100.0f, (i & 2) ? 20.0f : 0.0f,
                                                                 (i & 4) ? 100.0f : -100.0f});
                lo = glm::min(lo, glm::vec2(p));
                hi = glm::max(hi, glm::vec2(p));
              }
              for (int axis = 0; axis < 2; ++axis) {
                EXPECT_GE(-1.0f, lo[axis] - texel - 1e-4f) << count << " cascades, fit " << int(fit) << " " << snap;
                EXPECT_LE(1.0f, hi[axis] + texel + 1e-4f) << count << " cascades, fit " << int(fit) << " " << snap;
              }
            }
}

TEST(RasterCascades, ReceiversOfTheSceneInsideTheSliceAreNotClippedInDepth) {
  // A point of the scene inside cascade i's slice has depth in [−1, 1].
  const Camera camera = walker();
  const Cascades cascades = fit_cascades(camera, kSun, kScene, options(4, CascadeFit::Sphere, true), 1024);
  const PrimaryRays rays(camera);
  int checked = 0;
  for (float px : {10.5f, 160.5f, 300.5f})
    for (float py : {100.5f, 150.5f, 179.5f}) {
      const glm::vec3 d = rays.direction(px, py);
      if (d.y >= 0.0f) continue;
      const glm::vec3 ground = camera.position + d * (camera.position.y / -d.y);  // y = 0
      const float depth = view_depth(camera, ground);
      if (depth >= cascades.splits.back()) continue;
      const glm::vec3 p = ndc(cascades.cascades[std::size_t(cascades.index(depth))].view.view_projection, ground);
      EXPECT_LE(std::abs(p.x), 1.0f + 1e-5f) << px << ", " << py;
      EXPECT_LE(std::abs(p.y), 1.0f + 1e-5f) << px << ", " << py;
      EXPECT_LE(std::abs(p.z), 1.0f + 1e-5f) << px << ", " << py;
      ++checked;
    }
  EXPECT_GE(checked, 6);
}

// A world point's position on a cascade's map, in texels.
glm::vec2 texel_position(const Cascade& c, glm::vec3 p, int resolution) {
  return (glm::vec2(ndc(c.view.view_projection, p)) * 0.5f + 0.5f) * float(resolution);
}

TEST(RasterCascades, SnappedCascadesMoveByWholeTexels) {
  const int resolution = 2048;
  const Camera before = walker();
  const Cascades a = fit_cascades(before, kSun, kScene, options(4, CascadeFit::Sphere, true), resolution);
  const Cascades a_free = fit_cascades(before, kSun, kScene, options(4, CascadeFit::Sphere, false), resolution);
  // Move the camera sideways by 0.37 of the first cascade's texel.
  Camera after = before;
  const glm::vec3 shift = 0.37f * a.cascades[0].texel_world * camera_frame(before).right;
  after.position += shift;
  after.look_at += shift;
  const Cascades b = fit_cascades(after, kSun, kScene, options(4, CascadeFit::Sphere, true), resolution);
  const Cascades b_free = fit_cascades(after, kSun, kScene, options(4, CascadeFit::Sphere, false), resolution);
  // Any fixed world point then lands on the same sub-texel position: its
  // texel coordinates change by whole numbers. 2e-3 texel is float rounding
  // of coordinates ~100 through the matrices (2048 · 2⁻²⁴ · 100 ≈ 1e-2 world
  // texels of ~0.1 units).
  const glm::vec3 fixed_points[] = {{0, 0, 0}, {13.7f, 5.0f, -42.1f}};
  for (std::size_t i = 0; i < 4; ++i) {
    ASSERT_EQ(a.cascades[i].texel_world, b.cascades[i].texel_world) << "cascade " << i;
    for (glm::vec3 p : fixed_points) {
      const glm::vec2 moved =
          texel_position(b.cascades[i], p, resolution) - texel_position(a.cascades[i], p, resolution);
      EXPECT_NEAR(moved.x, std::round(moved.x), 2e-3f) << "cascade " << i;
      EXPECT_NEAR(moved.y, std::round(moved.y), 2e-3f) << "cascade " << i;
    }
  }
  // Without snapping the first cascade follows the camera by a fraction of a
  // texel: the check above would catch an unsnapped map.
  const glm::vec2 free_moved = texel_position(b_free.cascades[0], {0, 0, 0}, resolution) -
                               texel_position(a_free.cascades[0], {0, 0, 0}, resolution);
  EXPECT_GT(glm::length(free_moved - glm::round(free_moved)), 0.05f);
}

TEST(RasterCascades, SphereCascadesKeepTheirTexelSizeWhenTheCameraTurns) {
  const Camera camera = walker();
  Camera turned = camera;
  turned.look_at = camera.position + glm::vec3(glm::rotate(glm::mat4(1.0f), glm::radians(2.0f), glm::vec3(0, 1, 0)) *
                                               glm::vec4(camera.look_at - camera.position, 0.0f));
  const Cascades a = fit_cascades(camera, kSun, kScene, options(3, CascadeFit::Sphere, true), 1024);
  const Cascades b = fit_cascades(turned, kSun, kScene, options(3, CascadeFit::Sphere, true), 1024);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(a.cascades[i].texel_world, b.cascades[i].texel_world) << i;
}

TEST(RasterCascades, TexelsAreSmallestNearTheCamera) {
  // The farther cascades may all be clipped to the scene and share its
  // texel: no cascade's texel is larger than the next one's.
  const Cascades c = fit_cascades(walker(), kSun, kScene, options(4, CascadeFit::Sphere, true), 1024);
  for (std::size_t i = 1; i < 4; ++i) EXPECT_LE(c.cascades[i - 1].texel_world, c.cascades[i].texel_world) << i;
  EXPECT_LT(c.cascades[0].texel_world, c.cascades[3].texel_world);
  // The extent is what the matrix maps to NDC [−1, 1], per axis (a sphere's
  // window is square until the scene clips it).
  for (const Cascade& cascade : c.cascades) {
    EXPECT_FLOAT_EQ(cascade.texel_world, std::max(cascade.extent.x, cascade.extent.y) / 1024.0f);
    const glm::mat4 inverse = glm::inverse(cascade.view.view_projection);
    EXPECT_NEAR(glm::length(glm::vec3(inverse * glm::vec4(2, 0, 0, 0))), cascade.extent.x, 1e-4f * cascade.extent.x);
    EXPECT_NEAR(glm::length(glm::vec3(inverse * glm::vec4(0, 2, 0, 0))), cascade.extent.y, 1e-4f * cascade.extent.y);
  }
}

TEST(RasterCascades, IndexAtTheSplitsIsTheFartherCascade) {
  const Cascades c = fit_cascades(walker(), kSun, kScene, options(4, CascadeFit::Sphere, true), 1024);
  const std::vector<float>& s = c.splits;
  EXPECT_EQ(c.index(0.0f), 0);  // before near
  EXPECT_EQ(c.index(s[0]), 0);
  for (int i = 1; i < 4; ++i) {
    EXPECT_EQ(c.index(s[std::size_t(i)]), i) << i;
    EXPECT_EQ(c.index(std::nextafter(s[std::size_t(i)], 0.0f)), i - 1) << i;
  }
  EXPECT_EQ(c.index(s[4]), 3);
  EXPECT_EQ(c.index(2.0f * s[4]), 3);  // past far: the last
  // One cascade: always 0.
  const Cascades one = fit_cascades(walker(), kSun, kScene, options(1, CascadeFit::Sphere, true), 1024);
  EXPECT_EQ(one.index(one.splits[1] * 0.99f), 0);
  EXPECT_EQ(one.index(one.splits[1] * 2.0f), 0);
}

TEST(RasterCascades, BlendBandRisesLinearlyToTheNextCascade) {
  const Cascades c = fit_cascades(walker(), kSun, kScene, options(3, CascadeFit::Sphere, true), 1024);
  const float band = 0.2f;
  for (std::size_t i = 0; i < 2; ++i) {
    const float begin = c.splits[i], end = c.splits[i + 1], width = band * (end - begin);
    EXPECT_EQ(c.blend_weight(end - 1.01f * width, band), 0.0f) << i;
    EXPECT_NEAR(c.blend_weight(end - 0.5f * width, band), 0.5f, 1e-3f) << i;
    EXPECT_NEAR(c.blend_weight(end - 1e-3f * width, band), 1.0f, 2e-3f) << i;
    EXPECT_EQ(c.blend_weight(end, band), 0.0f) << i;  // the next cascade alone
    EXPECT_EQ(c.blend_weight(end - 0.5f * width, 0.0f), 0.0f) << i;
  }
  EXPECT_EQ(c.blend_weight(c.splits[3] - 1e-3f, band), 0.0f);  // the last cascade has nothing to blend into
}

TEST(RasterCascades, EmptySceneHasNoMaps) {
  const Cascades c = fit_cascades(walker(), kSun, Bounds3{}, options(2, CascadeFit::Sphere, true), 1024);
  ASSERT_EQ(c.cascades.size(), 2u);
  EXPECT_EQ(c.cascades[0].view.kind, shared::DUO_SHADOW_NONE);
}

TEST(RasterCascades, OptionsReadTheirSettings) {
  Settings defaults;
  const CascadeOptions d = CascadeOptions::read(defaults);
  EXPECT_EQ(d.count, 1);
  EXPECT_EQ(d.to_string(), "1 cascade, lambda 0.5, sphere fit, snapped, blend 0.1");
  Settings settings;
  settings.set("shadow.cascades", 4);
  settings.set("shadow.cascade_lambda", 0.75);
  settings.set("shadow.cascade_fit", "box");
  settings.set("shadow.cascade_snap", false);
  settings.set("shadow.cascade_blend", 0.25);
  const CascadeOptions o = CascadeOptions::read(settings);
  EXPECT_NO_THROW(settings.require_all_used());
  EXPECT_EQ(o.to_string(), "4 cascades, lambda 0.75, box fit, not snapped, blend 0.25");
}

TEST(RasterCascades, BadSettingsNameTheSetting) {
  const std::pair<const char*, nlohmann::json> bad[] = {
      {"shadow.cascades", 5},         {"shadow.cascades", 0},          {"shadow.cascades", 2.5},
      {"shadow.cascade_lambda", 1.5}, {"shadow.cascade_lambda", -0.1}, {"shadow.cascade_fit", "tight"},
      {"shadow.cascade_snap", "yes"}, {"shadow.cascade_blend", 0.6},   {"shadow.cascade_blend", "wide"}};
  for (const auto& [key, value] : bad) {
    Settings settings;
    settings.set(key, value);
    try {
      CascadeOptions::read(settings);
      ADD_FAILURE() << key << "=" << value.dump() << " should be rejected";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace duo::raster
