// The reference on hard cases (issue 18): a huge ground plane, scenes far from
// the origin, a thin slab's contact shadow. Each test checks the ray tracer
// against an analytic answer or against the same scene at the origin, where
// any departure is a bug of the reference (raytrace/ray_offset.h, the
// camera-relative frame of common/scene/translate.h).
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/scene/scene_loader.h"
#include "common/scene/translate.h"
#include "tests/support/scene_builders.h"
#include "tests/support/test_output.h"
#include "test_scene.h"

namespace duo::test {
namespace {

Scene bundled(const std::string& name, std::vector<SceneOverride> overrides = {}) {
  return load_scene(std::filesystem::path(DUO_SCENES_DIR) / (name + ".json"), overrides);
}

// Where the pixel's primary ray meets the plane y = height, in double.
glm::dvec3 floor_point(const Camera& camera, int x, int y, double height) {
  const glm::dvec3 o(camera.position), d(pixel_direction(camera, x, y));
  return o + d * ((height - o.y) / d.y);
}

// Ambient occlusion on a 20 000-unit floor beside a 2-unit wall as long as the
// floor. A cosine-weighted hemisphere at distance d from an infinite wall of
// height h is occluded by the fraction F = (1 − d/√(d² + h²))/2 (the view
// factor of the wall), so ao = 1 − F. Pixels are binned by d, and each bin's
// mean of ao − (1 − F(d)) is compared with 0.
struct AoWallBin {
  double low, high, mean_error = 0.0;
  int pixels = 0;
};

std::vector<AoWallBin> ao_beside_a_wall(const std::string& offset_rule) {
  constexpr float kHalf = 10000.0f, kHeight = 2.0f;
  Scene scene;
  scene.source = "ao_beside_a_wall";
  // Straight down onto the floor in front of the wall (z = 0 plane, facing +z),
  // image rows running along z from −0.1 to 2.7.
  scene.camera = camera({0.0f, 8.0f, 1.3f}, {0.0f, 0.0f, 1.3f}, 32, 256, 19.85f, {0.0f, 0.0f, -1.0f});
  const std::uint32_t grey = add_material(scene, diffuse(glm::vec3(0.5f)));
  add_mesh(scene, ground(glm::vec3(0.0f), kHalf), grey, "floor");
  add_mesh(scene, make_quad({glm::vec3(-kHalf, 0, 0), glm::vec3(kHalf, 0, 0), glm::vec3(kHalf, kHeight, 0),
                             glm::vec3(-kHalf, kHeight, 0)}),
           grey, "wall");
  const Image image = render_with(scene, "ao", {{"spp", 512}, {"raytrace.offset", offset_rule}}).image;

  std::vector<AoWallBin> bins = {{0.05, 0.1}, {0.1, 0.25}};
  for (double d = 0.25; d < 2.5 - 1e-9; d += 0.25) bins.push_back({d, d + 0.25});
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      if (value(image, x, y, "objectid") != 1.0f) continue;
      const double d = floor_point(scene.camera, x, y, 0.0).z;
      const double expected = 1.0 - 0.5 * (1.0 - d / std::sqrt(d * d + double(kHeight) * kHeight));
      for (AoWallBin& bin : bins)
        if (d >= bin.low && d < bin.high) {
          bin.mean_error += double(value(image, x, y, "ao")) - expected;
          ++bin.pixels;
        }
    }
  for (AoWallBin& bin : bins) bin.mean_error /= std::max(bin.pixels, 1);
  return bins;
}

TEST(ReferencePrecision, AoBesideAWallOnAHugeFloorIsTheAnalyticViewFactor) {
  // Bound (issue 18): within 0.01 of 1 − F(d) in every bin from d = 0.05 to 2.5.
  // Noise: the smallest bin holds 128 pixels × 512 rays, a standard error of
  // ~0.002. Measured when written: at most 0.0007 off. Before, the floor's
  // rays rose 0.3 units (1/65536 of its 20 000-unit extent) and read up to 0.03
  // too bright: the control below lifts them by that much again (measured:
  // +0.0035 at d < 0.1 rising to +0.031 at d ≈ 1.4).
  for (const AoWallBin& bin : ao_beside_a_wall("robust")) {
    std::printf("AO beside the wall, d in [%.2f, %.2f): %d px, mean error %+.4f\n", bin.low, bin.high, bin.pixels,
                bin.mean_error);
    EXPECT_GT(bin.pixels, 100) << "d in [" << bin.low << ", " << bin.high << ")";
    EXPECT_LT(std::fabs(bin.mean_error), 0.01) << "d in [" << bin.low << ", " << bin.high << ")";
  }
  double worst = 0.0;
  for (const AoWallBin& bin : ao_beside_a_wall("naive:0.3")) {
    std::printf("  lifted 0.3: d in [%.2f, %.2f) mean error %+.4f\n", bin.low, bin.high, bin.mean_error);
    worst = std::max(worst, bin.mean_error);
  }
  EXPECT_GT(worst, 0.02) << "a 0.3-unit lift must show as brighter AO: the check above could fail";
}

// Of all pixels, the fraction that see the same shape in both images and whose
// sun visibility (lit or not, at 0.5) differs; and the fraction that see
// another shape.
struct Change {
  double visibility = 0.0, objectid = 0.0;
};
Change change(const Image& a, const Image& b) {
  int visibility = 0, objectid = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const bool same = value(a, x, y, "objectid") == value(b, x, y, "objectid");
      objectid += same ? 0 : 1;
      visibility += same && (value(a, x, y, "visibility.sun") > 0.5f) != (value(b, x, y, "visibility.sun") > 0.5f);
    }
  const double pixels = double(a.width()) * a.height();
  return {visibility / pixels, objectid / pixels};
}

TEST(ReferencePrecision, AcneGrazingFarFromTheOriginKeepsItsShadows) {
  // The offset is applied in double and rounded once, so far away the vertices
  // are the floats nearest their exact places: at 1e6 (spacing 6.25 cm) the
  // crate, ball and slab are a slightly different shape, whose silhouettes and
  // shadow edges (11× longer than a height error under the 5° sun) move. So
  // two checks:
  // - The reference itself: the far image equals the image of the same float
  //   geometry translated back to the origin (exactly, in double). Tolerance:
  //   zero pixels, id or visibility.
  // - Against the scene authored at the origin (issue 18): at most 0.1 % of
  //   pixels at 1e5 and 0.5 % at 1e6 change their sun visibility while seeing
  //   the same shape. Measured when written: 0.034 % and 0.46 % (and 0.007 %
  //   and 0.11 % of pixels see another shape). Before: 5.4 % at 1e5.
  const Image origin = render(bundled("acne-grazing")).image;
  for (const char* offset : {"1e5", "1e6"}) {
    SCOPED_TRACE(std::string("offset ") + offset);
    const Scene far = bundled("acne-grazing", {{"offset", offset}});
    Scene moved_back = far;
    translate(moved_back, glm::dvec3(-std::stod(offset)));
    const Image far_image = render(far).image;
    const Change self = change(far_image, render(moved_back).image);
    EXPECT_EQ(self.visibility, 0.0);
    EXPECT_EQ(self.objectid, 0.0);
    const Change authored = change(origin, far_image);
    EXPECT_LE(authored.visibility, std::string(offset) == "1e5" ? 0.001 : 0.005);
    RecordProperty(std::string("visibility_change_") + offset, std::to_string(authored.visibility));
    save_if_failed(far_image, std::string("acne_grazing_") + offset);
  }
}

TEST(ReferencePrecision, AHugeOpenFloorNeverShadowsItself) {
  // A 20 000-unit floor alone under a sun 0.5°, 2° and 30° up, at offsets 0,
  // 1e5 and 1e6. An open plane cannot shadow itself. Tolerance: zero pixels.
  for (double offset : {0.0, 1e5, 1e6})
    for (float elevation : {0.5f, 2.0f, 30.0f}) {
      const glm::vec3 at(static_cast<float>(offset));
      Scene scene;
      scene.source = "huge_floor";
      scene.camera = camera(at + glm::vec3(0, 6, 14), at, 160, 120, 60.0f);
      add_mesh(scene, ground(at, 10000.0f), add_material(scene, diffuse(glm::vec3(0.7f))), "floor");
      const float e = glm::radians(elevation), a = glm::radians(30.0f);
      scene.lights.push_back(directional("sun", -glm::vec3(std::cos(e) * std::cos(a), std::sin(e), std::cos(e) * std::sin(a)),
                                         glm::vec3(3.0f)));
      const Image image = render(scene).image;
      int floor = 0, shadowed = 0;
      for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
          if (value(image, x, y, "objectid") == 1.0f) {
            ++floor;
            shadowed += value(image, x, y, "visibility.sun") < 1.0f ? 1 : 0;
          }
      EXPECT_GT(floor, 8000) << "offset " << offset << ", sun " << elevation << "°";
      EXPECT_EQ(shadowed, 0) << "offset " << offset << ", sun " << elevation << "°";
    }
}

// Whether the segment from o along d (t > 0) crosses triangle (a, b, c), in double.
bool ray_crosses(glm::dvec3 o, glm::dvec3 d, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
  const glm::dvec3 e1 = b - a, e2 = c - a, q = glm::cross(d, e2);
  const double det = glm::dot(e1, q);
  if (det == 0.0) return false;
  const glm::dvec3 s = o - a;
  const double u = glm::dot(s, q) / det;
  const glm::dvec3 r = glm::cross(s, e1);
  const double v = glm::dot(d, r) / det, t = glm::dot(e2, r) / det;
  return u >= 0.0 && v >= 0.0 && u + v <= 1.0 && t > 0.0;
}

bool shadowed_by(const TriangleMesh& mesh, glm::dvec3 p, glm::dvec3 to_light) {
  for (const glm::uvec3& t : mesh.triangles)
    if (ray_crosses(p, to_light, mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z])) return true;
  return false;
}

TEST(ReferencePrecision, AThinSlabKeepsItsContactShadowFarFromTheOrigin) {
  // contact.json's 2 cm slab under its 40° sun, seen from 0.6 units above the
  // corner its shadow falls past (128², 1.6 mm per pixel): the shadow beyond
  // the slab's edge is 2.4 cm wide. Each floor pixel's answer is the slab's
  // own triangles (as loaded: at 1e5 they are rounded to 7.8 mm) crossed in
  // double by the ray towards the sun; pixels whose answer changes within
  // 2 pixels (3 mm) of them are left out. Tolerance: every other pixel agrees
  // (measured when written: 1611 shadow and 6283 lit pixels at 0, 1932 and 6089
  // at 1e5, where the rounded slab is 2.3 cm thick). The check can fail: with
  // raytrace.offset=naive:0.01 684 of the 1611 contact-shadow pixels are lit;
  // before, the lift at 1e5 was 2 units.
  for (const char* offset : {"0", "1e5"}) {
    const Scene scene = bundled("contact", {{"offset", offset},
                                            {"camera.position", "[2.0, 0.6, 0.06]"},
                                            {"camera.look_at", "[1.99, 0, 0.06]"},
                                            {"camera.up", "[0, 0, -1]"},
                                            {"camera.vfov_deg", "19"},
                                            {"camera.width", "128"},
                                            {"camera.height", "128"}});
    const Image image = render(scene).image;
    const TriangleMesh* slab = nullptr;
    for (const TriangleMesh& m : scene.meshes) slab = m.name == "slab" ? &m : slab;
    ASSERT_NE(slab, nullptr);
    const double floor_y = double(scene.meshes[0].positions[0].y);
    const glm::dvec3 to_light = -glm::dvec3(scene.lights[0].direction);
    constexpr double kMargin = 0.003;
    int shadow = 0, shadow_dark = 0, lit = 0, lit_lit = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        if (value(image, x, y, "objectid") != 1.0f) continue;  // the floor
        const glm::dvec3 g = floor_point(scene.camera, x, y, floor_y);
        const bool here = shadowed_by(*slab, g, to_light);
        bool certain = true;
        for (glm::dvec3 step : {glm::dvec3(kMargin, 0, 0), glm::dvec3(-kMargin, 0, 0), glm::dvec3(0, 0, kMargin),
                                glm::dvec3(0, 0, -kMargin)})
          certain &= shadowed_by(*slab, g + step, to_light) == here;
        if (!certain) continue;
        const bool vis = value(image, x, y, "visibility.sun") > 0.5f;
        (here ? shadow : lit) += 1;
        (here ? shadow_dark : lit_lit) += here ? !vis : vis;
      }
    EXPECT_GT(shadow, 500) << "offset " << offset;
    EXPECT_GT(lit, 500) << "offset " << offset;
    EXPECT_EQ(shadow_dark, shadow) << "offset " << offset << ": contact-shadow pixels lit";
    EXPECT_EQ(lit_lit, lit) << "offset " << offset << ": open floor pixels shadowed";
    save_if_failed(image, std::string("contact_slab_") + offset);
  }
}

}  // namespace
}  // namespace duo::test
