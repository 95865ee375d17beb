// The Embree wrapper (raytrace/embree/device.h): queries, and the watertightness
// that is the reason the backend turns on RTC_SCENE_FLAG_ROBUST.
#include "raytrace/embree/device.h"

#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

#include "common/scene/shapes.h"
#include "tests/support/scene_builders.h"

namespace duo::raytrace {
namespace {

TEST(EmbreeDevice, ReportsItsVersion) {
  embree::Device device;
  EXPECT_EQ(device.version(), "3.13.5");
  EXPECT_NO_THROW(device.check("nothing"));
}

TEST(EmbreeBvh, ClosestHitAndAnyHit) {
  embree::Device device;
  embree::Bvh bvh(device, {});
  const TriangleMesh near = test::translated(make_box(glm::vec3(1)), {0, 0, -5});
  const TriangleMesh far = test::translated(make_box(glm::vec3(1)), {0, 0, -10});
  EXPECT_EQ(bvh.add_triangles(near.positions, near.triangles), 0u);
  EXPECT_EQ(bvh.add_triangles(far.positions, far.triangles), 1u);
  bvh.commit();

  const embree::Hit hit = bvh.intersect({{0, 0, 0}, {0, 0, -1}, 0.0f, embree::kInfinity});
  ASSERT_TRUE(hit.found());
  EXPECT_EQ(hit.geometry, 0u);
  EXPECT_FLOAT_EQ(hit.t, 4.5f);  // the near box's front face
  EXPECT_GT(std::fabs(glm::normalize(hit.ng).z), 0.999f);
  EXPECT_FALSE(bvh.intersect({{0, 0, 0}, {0, 1, 0}, 0.0f, embree::kInfinity}).found());
  // tnear past the near box: the far one.
  EXPECT_EQ(bvh.intersect({{0, 0, 0}, {0, 0, -1}, 6.0f, embree::kInfinity}).geometry, 1u);
  EXPECT_TRUE(bvh.occluded({{0, 0, 0}, {0, 0, -1}, 0.0f, 20.0f}));
  EXPECT_FALSE(bvh.occluded({{0, 0, 0}, {0, 0, -1}, 0.0f, 4.0f}));  // the segment ends before the box
}

// Rays from inside a closed icosphere aimed exactly at points on its edges; the
// number that escape through the shared edges.
int edge_leaks(bool robust, int rays) {
  const TriangleMesh sphere = make_sphere(1.0f, 4);
  embree::Device device;
  embree::Bvh bvh(device, {.robust = robust});
  bvh.add_triangles(sphere.positions, sphere.triangles);
  bvh.commit();
  std::uint32_t state = 12345;
  auto next = [&state] {  // xorshift32: the same sequence on every platform
    state ^= state << 13, state ^= state >> 17, state ^= state << 5;
    return state;
  };
  auto unit = [&] { return float(next() >> 8) / float(1u << 24); };
  int leaks = 0;
  for (int i = 0; i < rays; ++i) {
    const glm::uvec3 t = sphere.triangles[next() % sphere.triangles.size()];
    const int e = int(next() % 3);
    const glm::vec3 a = sphere.positions[t[e]], b = sphere.positions[t[(e + 1) % 3]];
    const glm::vec3 target = a + unit() * (b - a);
    const glm::vec3 origin = 0.5f * glm::vec3(unit() - 0.5f, unit() - 0.5f, unit() - 0.5f);
    leaks += !bvh.intersect({origin, target - origin, 0.0f, embree::kInfinity}).found();
  }
  return leaks;
}

TEST(EmbreeBvh, RobustModeIsWatertightAlongSharedEdges) {
  // Tolerance: zero leaks in robust mode. Control: Embree's default test lets
  // several percent of these rays through (measured: ~6 %), so the assertion can
  // fail and the flag's ~15 % cost buys something. (Rays aimed exactly at a
  // vertex still leak at ~1 % in robust mode: Embree's Plücker test is watertight
  // along edges, not at vertices; a pixel ray passing within rounding distance of
  // a vertex is rare enough to accept.)
  EXPECT_EQ(edge_leaks(true, 200000), 0);
  EXPECT_GT(edge_leaks(false, 200000), 1000);
}

}  // namespace
}  // namespace duo::raytrace
