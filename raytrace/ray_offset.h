#pragma once
// Origins for secondary rays, as tight as the arithmetic allows.
//
// A ray leaving a hit point p must not find p's own triangle (or a coplanar
// neighbour) again, which happens when its origin sits on the wrong side of the
// triangle's plane as Embree computes it. Two errors put it there:
//
// 1. The hit point's own rounding. p is interpolated from the vertices,
//    p = b0·p0 + b1·p1 + b2·p2 in float, whose error per component is at most
//    γ(7)·(|b0·p0| + |b1·p1| + |b2·p2|), γ(n) = nε/(1 − nε), ε = 2⁻²⁴
//    (pbrt-v4, Pharr, Jakob & Humphreys, 4th ed., §6.8.5–6.8.6). Projected on
//    the normal, that is a few ulps of |p|: interpolation_error.
// 2. Embree's test. Its robust (Plücker) ray/triangle test subtracts the ray
//    origin from each vertex in float and then takes a float normal, so it sees
//    the plane displaced by up to a few ulps of the triangle's size, and more
//    on slivers, whose float normal is tilted by ~ε/sin(smallest angle).
//    Measured over triangles of aspect 1…3000, sizes 1…20 000 and positions up
//    to 3 sizes from the origin, 2.4·10⁷ rays at 0.01°–3° off the plane: the
//    lift needed beyond (1) was at most ε·E·0.6 on well-shaped triangles and
//    ε·E·0.19·s on slivers, E the largest side of the bounding box and
//    s = (longest edge)²/(2·area) (1.15 for an equilateral triangle, 2 for
//    half a square, 2700 for half a 1.5 cm × 40 m box face). plane_error takes
//    ε·E·(3 + 0.75·s): the survey's worst ray needed 0.22 of it
//    (ray_offset_test repeats a 1/25 sample of it and checks the margin).
//
// The origin moves along the geometric normal by the sum of the two, then each
// moved component one more float away from p, so rounding the sum cannot bring
// it back (pbrt-v4's OffsetRayOrigin). The ray starts at tnear = 0.
//
// Where this bound is small is decided by the frame. The ray tracer renders in
// the camera-relative frame (common/scene/translate.h), so (1) is a few ulps of
// the scene's size, not of the world position: 1e-5 units for a 40-unit scene
// at 1e6 instead of the 6 cm of a float there. (2) follows the triangle: a
// 20 000-unit ground quad lifts its rays by 5.4e-3 units, a Cornell-box wall
// (559 mm) by 1.5e-4 mm, a facet of a radius-1.2 icosphere by ~3e-8 units.
//
// Consequences:
// - A contact shadow or crease thinner than the lift vanishes: thinner than
//   5.4e-3 units on a 20 000-unit ground quad, than ~4e-7 of the distance to
//   the frame's origin elsewhere.
//   Split a huge receiver where thinner contacts matter.
// - A coplanar neighbour larger than the triangle has the larger plane error;
//   build_scene_bvh gives each triangle the largest plane error of the
//   triangles it shares a vertex with. Coplanar triangles that share no vertex
//   (overlapping quads, T-junctions) are not covered.
// - Before (Wächter & Binder's 256 ulps of |p| with a 1/65536-of-the-extent
//   floor, in world coordinates) the lift was 0.3 units on the 20 000-unit
//   floor and 2 units at 1e5, which lost the AO of a 2-unit wall's foot and
//   every contact shadow far from the origin (ray_offset_test,
//   robustness_test, far_from_origin_test).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include <glm/glm.hpp>

namespace duo::raytrace {

inline constexpr float kUnitRoundoff = 0x1p-24f;  // ε: half a float ulp at 1

// γ(n) = nε/(1 − nε): the bound on n rounded float operations (Higham).
constexpr float gamma_bound(int n) { return float(n) * kUnitRoundoff / (1.0f - float(n) * kUnitRoundoff); }

// The distance along unit normal n within which p = b0·p0 + b1·p1 + b2·p2,
// computed in float, lies from the exact point: γ(7)·Σ|bᵢ·pᵢ| projected on |n|.
inline float interpolation_error(glm::vec3 b, glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 n) {
  const glm::vec3 error = gamma_bound(7) * (glm::abs(b.x * p0) + glm::abs(b.y * p1) + glm::abs(b.z * p2));
  return glm::dot(glm::abs(n), error);
}

// The largest side of the bounding box of a triangle.
inline float triangle_extent(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 size = glm::max(a, glm::max(b, c)) - glm::min(a, glm::min(b, c));
  return std::max(size.x, std::max(size.y, size.z));
}

// How far from triangle (a, b, c)'s plane Embree's robust test may place a ray
// origin on the wrong side of it, world units: ε·E·(3 + 0.75·s) (above). 0 for a
// zero-area triangle, which the BVH leaves out.
inline float plane_error(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const float twice_area = glm::length(glm::cross(b - a, c - a));
  if (!(twice_area > 0.0f)) return 0.0f;
  const float longest2 = std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
  const float sliver = longest2 / twice_area;
  return kUnitRoundoff * triangle_extent(a, b, c) * (3.0f + 0.75f * sliver);
}

// The next float after x towards +∞ (up) or −∞. From 0 it steps to the smallest
// normal float, not a denormal, which tracing threads read as 0 (FTZ/DAZ).
inline float next_float(float x, bool up) {
  if (std::isinf(x) || std::isnan(x)) return x;
  if (x == 0.0f) return up ? std::numeric_limits<float>::min() : -std::numeric_limits<float>::min();
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
  return std::bit_cast<float>((x > 0.0f) == up ? bits + 1 : bits - 1);
}

// The origin of a ray leaving p through the side of unit geometric normal n:
// p + lift·n, each moved component one float farther. `lift` (world units) is
// interpolation_error + the triangle's plane_error.
inline glm::vec3 offset_ray_origin(glm::vec3 p, glm::vec3 n, float lift) {
  glm::vec3 out = p + lift * n;
  for (int i = 0; i < 3; ++i)
    if (n[i] != 0.0f) out[i] = next_float(out[i], n[i] > 0.0f);
  return out;
}

// Wächter & Binder, "A Fast and Robust Method for Avoiding Self-Intersection",
// Ray Tracing Gems (2019) ch. 6: 256 ulps of each component along n (1/65536
// absolute below 1/32). For points whose triangle is not known (baked AO
// samples, whose own error is a GPU interpolation's), where no tighter bound
// can be derived.
inline glm::vec3 wachter_binder_offset(glm::vec3 p, glm::vec3 n) {
  constexpr float kOrigin = 1.0f / 32.0f, kFloatScale = 1.0f / 65536.0f, kIntScale = 256.0f;
  glm::vec3 out;
  for (int i = 0; i < 3; ++i) {
    // Adding to the bit pattern moves away from zero for either sign, so the
    // step is negated when p and n point opposite ways. Unsigned arithmetic
    // wraps instead of overflowing; the result is the same bits.
    const auto ulps = std::uint32_t(std::int32_t(kIntScale * n[i]));
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(p[i]);
    const float moved = std::bit_cast<float>(p[i] < 0.0f ? bits - ulps : bits + ulps);
    out[i] = std::fabs(p[i]) < kOrigin ? p[i] + kFloatScale * n[i] : moved;
  }
  return out;
}

}  // namespace duo::raytrace
