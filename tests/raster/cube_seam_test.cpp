// Cube shadow maps: filtered penumbrae across a face seam. A point light at
// (0, 2, 0) over a floor at y = 0 sees the floor through its −Y face where
// |x| < 2 and through its +X face beyond: the seam is the floor's line x = 2
// (45° from straight down). A thin plate at y = 1 whose edge projects exactly
// onto that line puts the shadow edge on the seam, so half of every filter
// footprint there lies on the other face. The camera looks straight down at
// the strip 1.5 < x < 2.5, rows running across the edge.
//
// Measure: the largest visibility step between horizontally adjacent pixels
// over the middle rows (the edge's profile). A filter that samples only the
// receiver's face cuts its penumbra at the seam and jumps there; one whose
// taps cross the edge ramps smoothly through it. The same scene rotated 10°
// about the z axis through the light (edge inside the +X face, 19 texels from
// any seam) gives the filter's own step without a seam.
//
// Measured when written (llvmpipe, 96², 128² faces), largest step on the seam
// / off it:
//                               taps in the receiver's face   crossing edges
//   pcf 3×3, slope                 0.333 / 0.087               0.111 / 0.087
//   pcf 3×3, slope+receiver_plane  0.333 / 0.087               0.111 / 0.087
//   pcss 64 taps, +receiver_plane  0.484 / 0.137               0.150 / 0.137
// Before, the faces were filtered apart (no seamless filtering: a staircase
// of 1/3 steps, one kernel column per texel) and the receiver-plane taps were
// clamped to the receiver's face (the penumbra cut at the seam). The seam's
// texels are 0.75× the off-seam ones (cos² 45° against cos² 35°), so a clean
// ramp steps 0.087/0.75 ≈ 0.12 there.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "common/scene/shapes.h"
#include "tests/support/scene_builders.h"
#include "tests/support/test_output.h"
#include "test_scenes.h"

namespace duo::raster {
namespace {

constexpr glm::vec3 kLight{0.0f, 2.0f, 0.0f};
constexpr int kSize = 96;         // pixels: ~0.0104 world units each, ~3 per shadow texel at the seam
constexpr int kResolution = 128;  // texels per cube face: a texel is ~0.031 floor units across the seam

// Positions (and normals) turned by `degrees` about the z axis through the light.
glm::vec3 turn(glm::vec3 p, float degrees, bool direction = false) {
  const glm::mat4 r = glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::vec3(0, 0, 1));
  return direction ? glm::vec3(r * glm::vec4(p, 0.0f)) : glm::vec3(r * glm::vec4(p - kLight, 1.0f)) + kLight;
}
TriangleMesh turned(TriangleMesh mesh, float degrees) {
  for (glm::vec3& p : mesh.positions) p = turn(p, degrees);
  for (glm::vec3& n : mesh.normals) n = turn(n, degrees, true);
  return mesh;
}

// The scene of the header, turned by `degrees` (0: edge on the seam).
Scene seam_scene(float degrees) {
  Scene scene;
  scene.source = "cube_seam";
  scene.camera = test::camera(turn({2, 6, 0}, degrees), turn({2, 0, 0}, degrees), kSize, kSize, 9.5f,
                              turn({0, 0, -1}, degrees, true));
  const std::uint32_t white = test::add_material(scene, test::diffuse(glm::vec3(0.8f)));
  test::add_mesh(scene, turned(make_quad({glm::vec3(-1, 0, -3), glm::vec3(-1, 0, 3), glm::vec3(5, 0, 3),
                                          glm::vec3(5, 0, -3)}),
                               degrees),
                 white, "floor");
  // Top face at y = 1.005 with its +x edge at x = 0.995: the edge's shadow
  // falls at x = 0.995·2/(2 − 1.005) = 2.0, the seam.
  test::add_mesh(scene, turned(test::translated(make_box({2.0f, 0.01f, 1.2f}), {-0.005f, 1.0f, 0.0f}), degrees),
                 white, "plate");
  Light light = test::point("lamp", kLight, glm::vec3(4.0f));
  light.radius = 0.05f;  // PCSS: a penumbra of ~4 texels at the seam
  scene.lights.push_back(light);
  scene.environment.radiance = glm::vec3(0.1f);
  return scene;
}

// Largest |Δ visibility| between horizontal neighbours over the middle rows
// (|z| < 0.25: clear of the plate's corners and the ±Z faces).
float max_step(const Image& image) {
  const int v = image.channel("visibility.lamp");
  float step = 0.0f;
  for (int y = kSize / 4; y < 3 * kSize / 4; ++y)
    for (int x = 0; x + 1 < kSize; ++x) step = std::max(step, std::abs(image.at(x + 1, y, v) - image.at(x, y, v)));
  return step;
}

struct Steps {
  float seam, off_seam;
};

Steps measure(const std::string& name, const test::SettingList& filter) {
  test::SettingList settings = {{"shadow.resolution", kResolution}};
  settings.insert(settings.end(), filter.begin(), filter.end());
  Steps s{};
  const RenderResult seam = test::render_raster(seam_scene(0.0f), settings);
  const RenderResult off = test::render_raster(seam_scene(10.0f), settings);
  test::maybe_write(seam.image, name + "_seam");
  test::maybe_write(off.image, name + "_off_seam");
  s.seam = max_step(seam.image);
  s.off_seam = max_step(off.image);
  std::printf("%s: largest step %.3f on the seam, %.3f off it\n", name.c_str(), s.seam, s.off_seam);
  return s;
}

// The hard filter is the baseline the others blur: its edge on the seam
// must be there (a test that could pass with no shadow at all otherwise).
TEST(CubeSeam, HardEdgeLiesOnTheSeam) {
  const Steps s = measure("cube_seam_hard", {{"shadow.filter", "hard"}});
  EXPECT_EQ(s.seam, 1.0f);
  EXPECT_EQ(s.off_seam, 1.0f);
}

TEST(CubeSeam, PcfRampsThroughTheSeam) {
  for (const char* bias : {"slope", "slope+receiver_plane"}) {
    SCOPED_TRACE(bias);
    const Steps s = measure(std::string("cube_seam_pcf_") + bias, {{"shadow.filter", "pcf"}, {"shadow.bias", bias}});
    // 0.2: above a clean ramp on the seam's smaller texels (0.12), below the
    // 1/3 a kernel column adds when the faces are filtered apart or cut.
    EXPECT_LT(s.seam, 0.2f);
    EXPECT_LT(s.off_seam, 0.2f);
  }
}

TEST(CubeSeam, PcssRampsThroughTheSeam) {
  const Steps s = measure("cube_seam_pcss",
                          {{"shadow.filter", "pcss"}, {"shadow.bias", "slope+receiver_plane"}, {"shadow.poisson_samples", 64}});
  // 0.25: above the disk's own rotation noise (0.14 off the seam, 0.15 on
  // it), well below the ~0.5 jump of a disk cut at the seam.
  EXPECT_LT(s.seam, 0.25f);
  EXPECT_LT(s.off_seam, 0.25f);
}

}  // namespace
}  // namespace duo::raster
