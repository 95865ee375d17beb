#include "raster/frustum_fit.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace duo::raster {
namespace {

// Margins that keep rounding from clipping the outermost geometry.
constexpr float kFarMargin = 1.01f;
constexpr float kNearMargin = 0.99f;

std::array<glm::vec3, 8> corners(const Bounds3& b) {
  std::array<glm::vec3, 8> c;
  for (int i = 0; i < 8; ++i)
    c[std::size_t(i)] = {(i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z};
  return c;
}

DepthRange finish(float nearest, float farthest, float min_near_over_far) {
  if (!(farthest > 0.0f)) return {1e-3f, 1.0f};  // nothing in front
  const float far = farthest * kFarMargin;
  const float near = std::max(nearest * kNearMargin, far * min_near_over_far);
  return {near, far};
}

}  // namespace

float box_distance(glm::vec3 p, const Bounds3& bounds) {
  const glm::vec3 outside = glm::max(glm::max(bounds.min - p, p - bounds.max), glm::vec3(0.0f));
  return glm::length(outside);
}

DepthRange fit_perspective_depth(glm::vec3 eye, glm::vec3 forward, float cos_corner, const Bounds3& bounds,
                                 float min_near_over_far) {
  if (bounds.empty()) return {1e-3f, 1.0f};
  // Depth along the axis is linear, so its maximum over the box is at a corner.
  float farthest = 0.0f;
  for (glm::vec3 c : corners(bounds)) farthest = std::max(farthest, glm::dot(c - eye, forward));
  // A point at distance d inside the frustum has axial depth ≥ d·cos θ.
  return finish(box_distance(eye, bounds) * cos_corner, farthest, min_near_over_far);
}

DepthRange fit_cube_depth(glm::vec3 eye, const Bounds3& bounds, float min_near_over_far) {
  if (bounds.empty()) return {1e-3f, 1.0f};
  // Axial depth on any face is at most the Euclidean distance; a 90° face's
  // corner rays make cos θ = 1/√3 with its axis.
  float farthest = 0.0f;
  for (glm::vec3 c : corners(bounds)) farthest = std::max(farthest, glm::length(c - eye));
  return finish(box_distance(eye, bounds) / std::sqrt(3.0f), farthest, min_near_over_far);
}

}  // namespace duo::raster
