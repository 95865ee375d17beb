#include "raster/shadow/light_view.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "raster/shaders/raster_shared.h"

namespace duo::raster {
namespace {

// GL's perspective (glm::perspective) or, reversed, the same x, y and w with
// z_clip = (n·z_view + f·n)/(f − n), so window depth z_clip/w =
// n·(f − d)/(d·(f − n)) at view depth d = −z_view. The coefficients are
// formed in double; the products stay small next to w, so nothing cancels.
glm::mat4 perspective(float fovy, float near, float far, bool reversed_z) {
  glm::mat4 m = glm::perspective(fovy, 1.0f, near, far);
  if (reversed_z) {
    const double n = near, f = far;
    m[2][2] = float(n / (f - n));
    m[3][2] = float(f * n / (f - n));
  }
  return m;
}

// glm::ortho or, reversed, clip z = (f + z_view)/(f − n): window depth (f − d)/(f − n).
glm::mat4 orthographic(glm::vec3 lo, glm::vec3 hi, float near, float far, bool reversed_z) {
  glm::mat4 m = glm::ortho(lo.x, hi.x, lo.y, hi.y, near, far);
  if (reversed_z) {
    const double n = near, f = far;
    m[2][2] = float(1.0 / (f - n));
    m[3][2] = float(f / (f - n));
  }
  return m;
}

// An up vector that is not parallel to `forward`.
glm::vec3 up_for(glm::vec3 forward) {
  return std::abs(forward.y) < 0.99f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
}

LightView directional(const Light& light, const Bounds3& bounds, bool reversed_z) {
  const glm::vec3 forward = glm::normalize(light.direction);
  const glm::vec3 center = bounds.center();
  const float radius = std::max(0.5f * glm::length(bounds.extent()), 1e-6f);
  const glm::mat4 view = glm::lookAt(center - forward * (2.0f * radius), center, up_for(forward));
  glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 c = {(i & 1) ? bounds.max.x : bounds.min.x, (i & 2) ? bounds.max.y : bounds.min.y,
                         (i & 4) ? bounds.max.z : bounds.min.z};
    const glm::vec3 v = glm::vec3(view * glm::vec4(c, 1.0f));
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  // A margin of 1% of the scene radius keeps the box's rim and its nearest
  // and farthest points off the map's edges and clip planes.
  const float margin = 0.01f * radius;
  lo -= margin;
  hi += margin;
  LightView result;
  result.kind = shared::DUO_SHADOW_2D;
  // View space looks down −z: the near plane is at distance −hi.z.
  result.view_projection = orthographic(lo, hi, -hi.z, -lo.z, reversed_z) * view;
  result.depth = {-hi.z, -lo.z};
  result.forward = forward;
  result.extent = {hi.x - lo.x, hi.y - lo.y};
  const float alpha = glm::radians(std::clamp(light.angular_radius_deg, 0.0f, 89.0f));
  result.light_size = std::tan(alpha);
  return result;
}

LightView spot(const Light& light, const Bounds3& bounds, bool reversed_z) {
  const glm::vec3 forward = glm::normalize(light.direction);
  const float half_angle = glm::radians(std::clamp(light.outer_deg, 1.0f, kMaxSpotHalfAngleDeg));
  // The square frustum's corner rays: tan θ = √2·tan(half angle).
  const float tan_corner = std::sqrt(2.0f) * std::tan(half_angle);
  const float cos_corner = 1.0f / std::sqrt(1.0f + tan_corner * tan_corner);
  LightView result;
  result.kind = shared::DUO_SHADOW_2D;
  result.depth = fit_perspective_depth(light.position, forward, cos_corner, bounds, kShadowMinNearOverFar);
  const glm::mat4 view = glm::lookAt(light.position, light.position + forward, up_for(forward));
  result.view_projection = perspective(2.0f * half_angle, result.depth.near, result.depth.far, reversed_z) * view;
  result.perspective = true;
  result.eye = light.position;
  result.forward = forward;
  result.extent = glm::vec2(2.0f * std::tan(half_angle));
  result.light_size = std::max(light.radius, 0.0f);
  return result;
}

LightView cube(const Light& light, const Bounds3& bounds, bool reversed_z) {
  // GL's cube-map faces: the direction's major axis picks the face, and the
  // face's (s, t) run along these right and down-the-face axes, so each face is
  // rendered looking down its axis with the matching up vector
  // (OpenGL 4.5 core, §8.13, table 8.19).
  static const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  static const glm::vec3 ups[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
  LightView result;
  result.kind = shared::DUO_SHADOW_CUBE;
  result.depth = fit_cube_depth(light.position, bounds, kShadowMinNearOverFar);
  const glm::mat4 projection = perspective(glm::radians(90.0f), result.depth.near, result.depth.far, reversed_z);
  for (int f = 0; f < 6; ++f)
    result.faces[std::size_t(f)] = projection * glm::lookAt(light.position, light.position + axes[f], ups[f]);
  result.perspective = true;
  result.eye = light.position;
  result.extent = glm::vec2(2.0f);  // 90° faces: 2·tan 45°
  result.light_size = std::max(light.radius, 0.0f);
  return result;
}

// An area light is shadowed from the point at its centroid (its own mesh is
// left out of its map: LightView::excluded_mesh), its size for PCSS the
// radius of the disk of the same area.
Light area_light(const Light& light) {
  Light centre = light;
  centre.radius = std::sqrt(std::max(light.area, 0.0f) / 3.14159265358979f);
  return centre;
}

}  // namespace

LightView fit_light_view(const Light& light, const Bounds3& bounds, bool reversed_z) {
  if (bounds.empty()) return {};
  switch (light.type) {
    case LightType::Directional: return directional(light, bounds, reversed_z);
    case LightType::Spot:
      if (light.outer_deg <= kMaxSpotHalfAngleDeg) return spot(light, bounds, reversed_z);
      return cube(light, bounds, reversed_z);
    case LightType::Area: {  // a cosine lobe reaches 90° (and both sides when two-sided): a cube at the centre
      LightView view = cube(area_light(light), bounds, reversed_z);
      view.excluded_mesh = light.mesh;
      return view;
    }
    case LightType::Point: break;
  }
  return cube(light, bounds, reversed_z);
}

}  // namespace duo::raster
