// Wächter & Binder origins (raytrace/ray_offset.h), checked on their own and
// against Embree through the backend's wrapper.
#include "raytrace/ray_offset.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "common/scene/shapes.h"
#include "raytrace/embree/device.h"

namespace duo::raytrace {
namespace {

TEST(RayOffset, WachterBinderMovesToTheNormalSideByABoundedAmount) {
  const std::vector<float> coordinates = {0.0f, 1e-6f, -0.01f, 0.03f, -0.5f, 1.0f, 3.7f, -123.4f, 1e5f, -1e5f, 3e6f};
  const std::vector<glm::vec3> normals = {glm::normalize(glm::vec3(1, 2, 3)), glm::normalize(glm::vec3(-1, 0.1f, -4)),
                                          {0, 1, 0}, {0, 0, -1}};
  for (float a : coordinates)
    for (float b : coordinates)
      for (glm::vec3 n : normals) {
        const glm::vec3 p(a, b, -a);
        const glm::vec3 q = wachter_binder_offset(p, n);
        // Strictly onto n's side (in double, so rounding of the check cannot decide).
        EXPECT_GT(glm::dot(glm::dvec3(q) - glm::dvec3(p), glm::dvec3(n)), 0.0) << "p " << a << "," << b;
        for (int i = 0; i < 3; ++i) {
          // Per component: at most 256 ulps (2^-15 relative; 2^-14 allows a binade
          // crossing) or, near zero, the absolute 1/65536 (plus the rounding of the sum).
          const double bound =
              std::fabs(p[i]) < 1.0f / 32.0f ? 1.001 / 65536.0 : std::ldexp(std::fabs(p[i]), -14);
          EXPECT_LE(std::fabs(double(q[i]) - double(p[i])), bound) << "component " << i << " of " << p[i];
          if (n[i] == 0.0f) {
            EXPECT_EQ(q[i], p[i]) << "a zero normal component must not move";
          }
        }
      }
}

TEST(RayOffset, ExtentFloorOnlyEverMovesFartherAlongTheNormal) {
  const glm::vec3 n = glm::normalize(glm::vec3(0.3f, -0.8f, 0.5f));
  for (glm::vec3 p : {glm::vec3(0.0f), glm::vec3(0.01f, -0.02f, 0.0f), glm::vec3(1e5f, 3.0f, -1e5f)})
    for (float extent : {0.0f, 1.0f, 400.0f}) {
      const glm::vec3 wb = wachter_binder_offset(p, n), q = offset_ray_origin(p, n, extent);
      for (int i = 0; i < 3; ++i) EXPECT_GE((q[i] - wb[i]) * n[i], 0.0f) << "never closer than W&B";
      // ...and at least the floor along n, up to float rounding of p + floor·n.
      EXPECT_GE(glm::dot(glm::dvec3(q) - glm::dvec3(p), glm::dvec3(n)), 0.999 * extent / 65536.0);
    }
  EXPECT_EQ(offset_ray_origin(glm::vec3(5.0f), n, 0.0f), wachter_binder_offset(glm::vec3(5.0f), n));
}

// Shadow rays leaving a big tilted quad at 1° above its surface, from points
// interpolated from its vertices as the integrator computes them. The quad lies
// in a plane through `offset` that contains the z axis direction, so near
// offset = 0 its points have x and y near zero: W&B's weakest spot.
// Returns how many of `count`² rays report their own quad as an occluder.
enum class Origin { Unmoved, WachterBinder, Backend };
int self_hits(glm::vec3 offset, Origin method, int count) {
  const glm::vec3 u(0, 0, 1);
  const glm::vec3 v = glm::normalize(glm::vec3(std::cos(0.5f), std::sin(0.5f), 0));  // 29° off the x axis
  const float half = 200.0f;
  TriangleMesh quad = make_quad({offset - half * u - half * v, offset + half * u - half * v,
                                 offset + half * u + half * v, offset - half * u + half * v});
  embree::Device device;
  embree::Bvh bvh(device, {});
  bvh.add_triangles(quad.positions, quad.triangles);
  bvh.commit();

  const glm::vec3 c0 = quad.positions[0], c1 = quad.positions[1], c2 = quad.positions[2];
  const glm::vec3 ng = glm::normalize(glm::cross(c1 - c0, c2 - c0));
  const float extent = triangle_extent(c0, c1, c2);
  const float grazing = glm::radians(1.0f);
  int hits = 0;
  for (int i = 0; i < count; ++i)
    for (int j = 0; j < count; ++j) {
      // Barycentrics on triangle 0 (c0, c1, c2), clustered around its middle
      // (b2 ≈ 0.5), which lies on the line through `offset` along u.
      const float b1 = 0.05f + 0.4f * float(i) / float(count);
      const float b2 = 0.5f + 1e-4f * float(j - count / 2);
      const glm::vec3 p = (1.0f - b1 - b2) * c0 + b1 * c1 + b2 * c2;
      // Alternate the direction across and along the surface.
      const glm::vec3 along = (i + j) % 2 ? u : v;
      const glm::vec3 wi = glm::normalize(std::cos(grazing) * along + std::sin(grazing) * ng);
      const glm::vec3 origin = method == Origin::Unmoved         ? p
                               : method == Origin::WachterBinder ? wachter_binder_offset(p, ng)
                                                                 : offset_ray_origin(p, ng, extent);
      hits += bvh.occluded({origin, wi, 0.0f, embree::kInfinity}) ? 1 : 0;
    }
  return hits;
}

TEST(RayOffset, NoSelfHitsAtGrazingAnglesNearAndFarFromTheOrigin) {
  // Tolerance: zero self-hits. The offset is meant to be conservative; a single
  // hit is a bug, not noise.
  for (glm::vec3 offset : {glm::vec3(0.0f), glm::vec3(1e5f, -1e5f, 1e5f)}) {
    SCOPED_TRACE("quad through " + std::to_string(offset.x));
    EXPECT_EQ(self_hits(offset, Origin::Backend, 100), 0);
    // Control: the same rays from the unmoved points do hit their own quad, so
    // the check above can fail (rounding leaves about half the points below it).
    EXPECT_GT(self_hits(offset, Origin::Unmoved, 100), 1000);
  }
  // Why the extent floor: near the origin, W&B alone is not enough for Embree.
  EXPECT_GT(self_hits(glm::vec3(0.0f), Origin::WachterBinder, 100), 0);
}

}  // namespace
}  // namespace duo::raytrace
