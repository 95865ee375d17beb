#pragma once
// Warps from the unit square and the helpers Monte Carlo estimators share.
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace duo::raytrace {

inline constexpr float kPi = 3.14159265358979f;

// Shirley & Chiu's concentric map of [0,1)² onto the unit disk (area-preserving,
// low distortion, so stratification survives it).
inline glm::vec2 concentric_disk(glm::vec2 u) {
  const glm::vec2 o = 2.0f * u - 1.0f;
  if (o.x == 0.0f && o.y == 0.0f) return {0.0f, 0.0f};
  float r, theta;
  if (std::fabs(o.x) > std::fabs(o.y)) {
    r = o.x;
    theta = (kPi / 4.0f) * (o.y / o.x);
  } else {
    r = o.y;
    theta = kPi / 2.0f - (kPi / 4.0f) * (o.x / o.y);
  }
  return r * glm::vec2(std::cos(theta), std::sin(theta));
}

// Cosine-weighted direction about +z (Malley's method: lift the disk to the
// hemisphere); pdf = cos θ / π per steradian.
inline glm::vec3 cosine_hemisphere(glm::vec2 u) {
  const glm::vec2 d = concentric_disk(u);
  return {d.x, d.y, std::sqrt(std::max(0.0f, 1.0f - d.x * d.x - d.y * d.y))};
}
inline float cosine_hemisphere_pdf(float cos_theta) { return std::max(cos_theta, 0.0f) / kPi; }

// Uniform direction in the cone about +z with half-angle acos(cos_max);
// pdf = 1 / (2π (1 − cos_max)) per steradian.
inline glm::vec3 uniform_cone(glm::vec2 u, float cos_max) {
  const float cos_theta = 1.0f - u.x * (1.0f - cos_max);
  const float sin_theta = std::sqrt(std::max(0.0f, 1.0f - cos_theta * cos_theta));
  const float phi = 2.0f * kPi * u.y;
  return {sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta};
}
inline float uniform_cone_pdf(float cos_max) { return 1.0f / (2.0f * kPi * (1.0f - cos_max)); }

// Uniform point on a triangle as barycentrics (b1, b2) (the square-root warp).
inline glm::vec2 uniform_triangle(glm::vec2 u) {
  const float s = std::sqrt(u.x);
  return {1.0f - s, u.y * s};
}

// An orthonormal frame with z = n (Duff et al., "Building an Orthonormal Basis,
// Revisited", JCGT 6(1), 2017).
struct Frame {
  glm::vec3 x, y, z;
  explicit Frame(glm::vec3 n) : z(n) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float b = n.x * n.y * a;
    x = {1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x};
    y = {b, sign + n.y * n.y * a, -n.y};
  }
  glm::vec3 to_world(glm::vec3 v) const { return v.x * x + v.y * y + v.z * z; }
};

// Veach's power heuristic (β = 2) for one sample from each of two techniques.
inline float power_heuristic(float pdf_f, float pdf_g) {
  const float f = pdf_f * pdf_f, g = pdf_g * pdf_g;
  return f + g > 0.0f ? f / (f + g) : 0.0f;
}

// Sample `index` of `count` in jittered strata of [0,1)²: the first m² samples
// (m = ⌊√count⌋) take one cell of an m×m grid each, the rest are uniform.
inline int stratified2_grid(int count) { return std::max(1, int(std::sqrt(double(count)))); }  // m
// The same with m = stratified2_grid(count) computed once for a loop of samples.
inline glm::vec2 stratified2_in(int index, int m, glm::vec2 jitter) {
  if (index >= m * m) return jitter;
  const int column = index % m, row = index / m;
  return (glm::vec2(float(column), float(row)) + jitter) / float(m);
}
inline glm::vec2 stratified2(int index, int count, glm::vec2 jitter) {
  return stratified2_in(index, stratified2_grid(count), jitter);
}

inline float max_component(glm::vec3 v) { return std::max(v.x, std::max(v.y, v.z)); }
inline float luminance(glm::vec3 v) { return 0.2126f * v.x + 0.7152f * v.y + 0.0722f * v.z; }

}  // namespace duo::raytrace
