// Robust shadow-ray origins in the renderer: no self-shadowing acne on a large
// plane under a grazing light, near the world origin and 1e5 away from it, and
// contact shadows kept.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "raytrace/raytrace_renderer.h"
#include "tests/support/scene_builders.h"
#include "tests/support/test_output.h"
#include "test_scene.h"

namespace duo::test {
namespace {

struct Placement {
  const char* name;
  glm::vec3 offset;     // the whole scene is translated by this
  float tilt_deg;       // the plane (and everything on it) is rotated about z by this
};

class RaytraceRobustness : public ::testing::TestWithParam<Placement> {
 protected:
  // Rotation about z by the tilt, then translation: the "ground" frame.
  glm::vec3 place(glm::vec3 p) const {
    const float a = glm::radians(GetParam().tilt_deg);
    return GetParam().offset + glm::vec3(std::cos(a) * p.x - std::sin(a) * p.y, std::sin(a) * p.x + std::cos(a) * p.y, p.z);
  }
  glm::vec3 place_direction(glm::vec3 d) const { return place(d) - place(glm::vec3(0)); }

  TriangleMesh placed(TriangleMesh mesh) const {
    for (glm::vec3& p : mesh.positions) p = place(p);
    for (glm::vec3& n : mesh.normals) n = glm::normalize(place_direction(n));
    return mesh;
  }

  // A 400-unit plane, a camera 60 units off looking down at it at ~27°, and a
  // directional light 2° above the plane's horizon.
  Scene grazing_scene() const {
    Scene scene;
    scene.camera = camera(place({0, 30, 55}), place({0, 0, 0}), 256, 256);
    scene.camera.up = glm::normalize(place_direction({0, 1, 0}));
    scene.environment.radiance = glm::vec3(0.05f);
    const float elevation = glm::radians(2.0f);
    scene.lights.push_back(
        directional("sun", place_direction({-std::cos(elevation), -std::sin(elevation), 0.0f}), glm::vec3(3)));
    add_mesh(scene, placed(ground({0, 0, 0}, 200.0f)), add_material(scene, diffuse(glm::vec3(0.7f))), "plane");
    return scene;
  }
};

// Fraction of the plane's pixels with visibility 1.
double lit_fraction(const Image& image, int* plane_pixels) {
  int plane = 0, lit = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (value(image, x, y, "objectid") == 1.0f) {
        ++plane;
        lit += value(image, x, y, "visibility.sun") == 1.0f;
      }
  *plane_pixels = plane;
  return plane ? double(lit) / plane : 0.0;
}

TEST_P(RaytraceRobustness, GrazingLightLeavesNoAcneOnAnOpenPlane) {
  // Bound: visibility 1 on at least 99.9 % of the plane's pixels (at most ~65 of
  // ~64k). An open plane cannot shadow itself, and the backend measures 100 % in
  // all four placements. The bound is there to separate working offsets from
  // broken ones with room to spare on other Embree builds and ISAs: replacing the
  // offset (measured) gave 50-100 % acne for unmoved origins, 50 % at 1e5 for a
  // fixed 1e-4 epsilon in world coordinates, 1-9 % at 1e5 for 1e-2, and 0.52 %
  // (337 pixels, near the origin on the tilted plane) for Wächter & Binder's
  // offset without a term for Embree's own rounding.
  const Image image = render(grazing_scene()).image;
  int plane = 0;
  const double fraction = lit_fraction(image, &plane);
  EXPECT_GT(plane, 30000);
  EXPECT_GE(fraction, 0.999) << (1.0 - fraction) * plane << " of " << plane << " plane pixels self-shadowed";
  RecordProperty("lit_fraction", std::to_string(fraction));
  save_if_failed(image, std::string("raytrace_acne_") + GetParam().name);
}

TEST_P(RaytraceRobustness, NaiveEpsilonSelfShadowsFarFromTheOriginInWorldCoordinates) {
  // raytrace.offset=naive:1e-4 moves the origin 1e-4 along n. Traced in world
  // coordinates (raytrace.camera_relative=false), float spacing at 1e5 is
  // 7.8e-3, so the move is rounded away and the shadow ray restarts on (or
  // under) its own plane: bound > 10 % of the plane self-shadowed (about 50 %
  // measured), while the robust default in the camera-relative frame shows
  // none (the test above). Near the origin it is skipped: 1e-4 is many ulps
  // there.
  if (glm::length(GetParam().offset) < 1e4f) GTEST_SKIP() << "naive epsilon is adequate near the origin";
  const Image image =
      render_with(grazing_scene(), "raytrace", {{"raytrace.offset", "naive:1e-4"}, {"raytrace.camera_relative", false}})
          .image;
  int plane = 0;
  const double acne = 1.0 - lit_fraction(image, &plane);
  EXPECT_GT(plane, 30000);
  EXPECT_GT(acne, 0.10);
  RecordProperty("naive_acne_fraction", std::to_string(acne));
}

TEST_P(RaytraceRobustness, ContactShadowOfABoxStandingOnThePlaneIsKept) {
  // A 4-unit cube standing on the plane (its bottom face on it). Under the 2°
  // light its shadow runs ~115 units across the plane; the part of it within one
  // unit of the box's wall, where a too-large origin offset would let light in
  // under the box, must be dark; the plane away from the shadow stays free of acne.
  Scene scene = grazing_scene();
  const float half = 2.0f;
  add_mesh(scene, placed(translated(make_box(glm::vec3(2 * half)), {0, half, 0})), 0, "box");
  const Image image = render(scene).image;

  int contact = 0, contact_dark = 0, open = 0, open_lit = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      if (value(image, x, y, "objectid") != 1.0f) continue;
      // The plane point in the ground frame: undo the placement of the depth point.
      const glm::vec3 d = pixel_direction(scene.camera, x, y);
      const glm::dvec3 w = glm::dvec3(scene.camera.position) + double(value(image, x, y, "depth")) * glm::dvec3(d) -
                           glm::dvec3(GetParam().offset);
      const double a = -glm::radians(double(GetParam().tilt_deg));
      const glm::dvec3 g(std::cos(a) * w.x - std::sin(a) * w.y, std::sin(a) * w.x + std::cos(a) * w.y, w.z);
      const bool vis = value(image, x, y, "visibility.sun") == 1.0f;
      // The light comes from +x: the shadow lies at x < -half, |z| < half, and
      // reaches 2·half / tan 2° ≈ 115 units.
      const double shadow_length = 2.0 * half / std::tan(glm::radians(2.0));
      const double margin = 0.3;  // world units: a few pixel footprints (~0.1–0.3 here) off the shadow's edges
      if (g.x < -half - 0.05 && g.x > -half - 1.0 && std::fabs(g.z) < half - margin) {
        ++contact;
        contact_dark += !vis;
      } else if (g.x > -half + margin || std::fabs(g.z) > half + margin || g.x < -half - shadow_length - 5.0) {
        ++open;
        open_lit += vis;
      }
    }
  // Tolerance for the contact strip: every pixel dark. Light reaching it would be
  // a leak under the box, the error the reference must not make itself.
  EXPECT_GT(contact, 20);
  EXPECT_EQ(contact_dark, contact) << contact - contact_dark << " contact pixels lit";
  EXPECT_GT(open, 20000);
  EXPECT_GE(double(open_lit) / open, 0.999);
  save_if_failed(image, std::string("raytrace_contact_") + GetParam().name);
}

INSTANTIATE_TEST_SUITE_P(Placements, RaytraceRobustness,
                         ::testing::Values(Placement{"origin", glm::vec3(0.0f), 0.0f},
                                           Placement{"origin_tilted", glm::vec3(0.0f), 30.0f},
                                           Placement{"far", glm::vec3(1e5f), 0.0f},
                                           Placement{"far_tilted", glm::vec3(1e5f, -1e5f, 1e5f), 30.0f}),
                         [](const ::testing::TestParamInfo<Placement>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace duo::test
