// Robust ray origins (raytrace/ray_offset.h), checked on their own and
// against Embree through the backend's wrapper.
#include "raytrace/ray_offset.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "common/scene/shapes.h"
#include "raytrace/embree/device.h"
#include "raytrace/float_mode.h"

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

// The origin is at least `lift` along n from p (in double: rounding the sum
// must not bring it back; n is unit only up to its own rounding, 4ε allows
// for that), and at most lift plus one rounding and the extra float step per
// component.
TEST(RayOffset, OriginMovesAtLeastTheLiftAndOnlyAFloatMore) {
  const std::vector<glm::vec3> points = {glm::vec3(0.0f), {1e-3f, -2.0f, 5.0f}, {1e5f, 3.0f, -1e5f}, {-7e6f, 0.0f, 1.0f}};
  const std::vector<glm::vec3> normals = {{0, 1, 0}, glm::normalize(glm::vec3(0.3f, -0.8f, 0.5f)), {-1, 0, 0}};
  for (glm::vec3 p : points)
    for (glm::vec3 n : normals)
      for (float lift : {0.0f, 1e-9f, 3.6e-3f, 0.5f}) {
        const glm::vec3 q = offset_ray_origin(p, n, lift);
        const glm::dvec3 moved = glm::dvec3(q) - glm::dvec3(p);
        EXPECT_GE(glm::dot(moved, glm::dvec3(n)), double(lift) * (1.0 - 4.0 * kUnitRoundoff)) << "lift " << lift;
        EXPECT_GT(glm::dot(moved, glm::dvec3(n)), 0.0) << "a zero lift still leaves the surface";
        for (int i = 0; i < 3; ++i) {
          if (n[i] == 0.0f) {
            EXPECT_EQ(q[i], p[i]);
            continue;
          }
          const double ulp = std::max(double(std::nextafter(std::fabs(q[i]), INFINITY) - std::fabs(q[i])), 1e-37);
          EXPECT_LE(std::fabs(moved[i]), double(lift) * std::fabs(n[i]) + 2.0 * ulp) << "component " << i;
        }
      }
}

// interpolation_error bounds how far the float interpolation lands from the
// exact (double) point along the normal, for points near and far from the origin.
TEST(RayOffset, InterpolationErrorBoundsTheFloatHitPoint) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  int checked = 0;
  double worst = 0.0;  // largest observed error / bound
  for (float scale : {1.0f, 1e3f, 1e6f})
    for (int trial = 0; trial < 2000; ++trial) {
      const auto point = [&] { return scale * glm::vec3(unit(rng) - 0.3f, unit(rng) - 0.5f, unit(rng) - 0.7f); };
      const glm::vec3 p0 = point(), p1 = point(), p2 = point();
      const glm::dvec3 cross = glm::cross(glm::dvec3(p1) - glm::dvec3(p0), glm::dvec3(p2) - glm::dvec3(p0));
      if (!(glm::length(cross) > 0.0)) continue;
      const glm::dvec3 n = glm::normalize(cross);
      float u = unit(rng), v = unit(rng);
      if (u + v > 1.0f) u = 1.0f - u, v = 1.0f - v;
      const float w = 1.0f - u - v;
      const glm::vec3 p = w * p0 + u * p1 + v * p2;
      const glm::dvec3 exact = double(w) * glm::dvec3(p0) + double(u) * glm::dvec3(p1) + double(v) * glm::dvec3(p2);
      const double error = std::fabs(glm::dot(glm::dvec3(p) - exact, n));
      const double bound = interpolation_error({w, u, v}, p0, p1, p2, glm::vec3(n));
      EXPECT_LE(error, bound) << "scale " << scale;
      worst = std::max(worst, error / bound);
      ++checked;
    }
  EXPECT_GT(checked, 5000);
  RecordProperty("worst_error_over_bound", std::to_string(worst));
}

// Self-hits of rays leaving random triangles close to their plane. Triangles of
// aspect 1…3000 (apex height = base / aspect), sizes 1…20 000, centred up to 3
// sizes from the origin; rays 0.01°–3° off the plane, to either side. For each
// ray whose origin lifted by the interpolation error alone finds its own
// triangle, the smallest extra lift that stops it is found by bisection.
struct SelfHitSurvey {
  int rays = 0;
  int hits_without_plane_error = 0;  // lift = interpolation error only
  int hits_with_backend_lift = 0;    // lift = interpolation error + plane_error
  double worst_needed_over_plane_error = 0.0;
};

SelfHitSurvey survey_self_hits(int triangles_per_case, int rays_per_triangle) {
  ScopedFlushDenormals flush;  // as on the tracing threads
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  embree::Device device;
  SelfHitSurvey survey;
  for (float aspect : {1.0f, 4.0f, 30.0f, 300.0f, 3000.0f})
    for (float size : {1.0f, 400.0f, 20000.0f})
      for (float where : {0.0f, 0.3f, 1.0f, 3.0f})
        for (int trial = 0; trial < triangles_per_case; ++trial) {
          const auto random_unit = [&] {
            return glm::normalize(glm::vec3(unit(rng) - 0.5f, unit(rng) - 0.5f, unit(rng) - 0.5f));
          };
          const glm::vec3 n = random_unit();
          const glm::vec3 t = glm::normalize(glm::cross(n, glm::vec3(0.3f, 0.9f, 0.1f))), b = glm::cross(n, t);
          const glm::vec3 c = where * size * random_unit();
          const glm::vec3 v0 = c - 0.5f * size * t, v1 = c + 0.5f * size * t,
                          v2 = c + (unit(rng) - 0.5f) * size * t + (size / aspect) * b;
          const std::vector<glm::vec3> positions = {v0, v1, v2};
          const std::vector<glm::uvec3> indices = {{0, 1, 2}};
          embree::Bvh bvh(device, {});
          bvh.add_triangles(positions, indices);
          bvh.commit();
          const glm::vec3 ng = glm::normalize(glm::cross(v1 - v0, v2 - v0));
          const float plane = plane_error(v0, v1, v2);
          for (int k = 0; k < rays_per_triangle; ++k) {
            float u = unit(rng), v = unit(rng);
            if (u + v > 1.0f) u = 1.0f - u, v = 1.0f - v;
            const float w = 1.0f - u - v;
            const glm::vec3 p = w * v0 + u * v1 + v * v2;
            const glm::vec3 side = k % 2 ? ng : -ng;
            const float point_error = interpolation_error({w, u, v}, v0, v1, v2, side);
            const float elevation = glm::radians(std::pow(10.0f, -2.0f + 2.5f * unit(rng)));
            const float phi = 6.2831853f * unit(rng);
            const glm::vec3 dir = glm::normalize(std::cos(elevation) * (std::cos(phi) * t + std::sin(phi) * b) +
                                                 std::sin(elevation) * side);
            const auto hits = [&](float lift) {
              return bvh.occluded({offset_ray_origin(p, side, lift), dir, 0.0f, embree::kInfinity});
            };
            ++survey.rays;
            survey.hits_with_backend_lift += hits(point_error + plane) ? 1 : 0;
            if (!hits(point_error)) continue;
            ++survey.hits_without_plane_error;
            float low = 0.0f, high = plane;
            for (int i = 0; i < 16 && high > 0.0f; ++i) {
              const float mid = 0.5f * (low + high);
              (hits(point_error + mid) ? low : high) = mid;
            }
            survey.worst_needed_over_plane_error = std::max(survey.worst_needed_over_plane_error, double(high / plane));
          }
        }
  return survey;
}

TEST(RayOffset, PlaneErrorCoversEmbreesTestWithAMarginOnAnyTriangleShape) {
  const SelfHitSurvey s = survey_self_hits(40, 400);
  EXPECT_EQ(s.rays, 5 * 3 * 4 * 40 * 400);
  // Tolerance: zero. The lift is meant to be conservative; one self-hit is a bug.
  EXPECT_EQ(s.hits_with_backend_lift, 0);
  // Control: without the plane error, slivers and large triangles near the
  // origin do find themselves (4.3 % of these rays, measured when written),
  // so the check above can fail.
  EXPECT_GT(s.hits_without_plane_error, s.rays / 100);
  // The margin: no ray needed more than half of plane_error. Measured when
  // written: at most 0.144 of it here, 0.221 over 25× as many rays
  // (survey_self_hits(200, 2000)), so the bound holds with ≥ 4× to spare.
  EXPECT_LE(s.worst_needed_over_plane_error, 0.5);
  RecordProperty("worst_needed_over_plane_error", std::to_string(s.worst_needed_over_plane_error));
  std::printf("self-hit survey: %d rays, %d hit without the plane error, worst needed %.3f of it\n", s.rays,
              s.hits_without_plane_error, s.worst_needed_over_plane_error);
}

// Shadow rays leaving a big tilted quad at 1° above its surface, from points
// interpolated from its vertices as the integrator computes them. The quad lies
// in a plane through `offset` that contains the z axis direction, so near
// offset = 0 its points have x and y near zero.
// Returns how many of `count`² rays report their own quad as an occluder.
enum class Origin { Unmoved, Backend };
int self_hits(glm::vec3 offset, Origin method, int count) {
  ScopedFlushDenormals flush;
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
  const float grazing = glm::radians(1.0f);
  int hits = 0;
  for (int i = 0; i < count; ++i)
    for (int j = 0; j < count; ++j) {
      // Barycentrics on triangle 0 (c0, c1, c2), clustered around its middle
      // (b2 ≈ 0.5), which lies on the line through `offset` along u.
      const float b1 = 0.05f + 0.4f * float(i) / float(count);
      const float b2 = 0.5f + 1e-4f * float(j - count / 2);
      const float b0 = 1.0f - b1 - b2;
      const glm::vec3 p = b0 * c0 + b1 * c1 + b2 * c2;
      // Alternate the direction across and along the surface.
      const glm::vec3 along = (i + j) % 2 ? u : v;
      const glm::vec3 wi = glm::normalize(std::cos(grazing) * along + std::sin(grazing) * ng);
      const float lift = interpolation_error({b0, b1, b2}, c0, c1, c2, ng) + plane_error(c0, c1, c2);
      const glm::vec3 origin = method == Origin::Unmoved ? p : offset_ray_origin(p, ng, lift);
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
}

}  // namespace
}  // namespace duo::raytrace
