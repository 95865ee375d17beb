#include "raster/shadow/light_view.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "common/scene/area_light.h"
#include "raster/shaders/raster_shared.h"

namespace duo::raster {
namespace {

// An up vector that is not parallel to `forward`.
glm::vec3 up_for(glm::vec3 forward) {
  return std::abs(forward.y) < 0.99f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
}

LightView directional(const Light& light, const Bounds3& bounds) {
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
  result.view_projection = glm::ortho(lo.x, hi.x, lo.y, hi.y, -hi.z, -lo.z) * view;
  result.depth = {-hi.z, -lo.z};
  return result;
}

LightView spot(const Light& light, const Bounds3& bounds) {
  const glm::vec3 forward = glm::normalize(light.direction);
  const float half_angle = glm::radians(std::clamp(light.outer_deg, 1.0f, kMaxSpotHalfAngleDeg));
  // The square frustum's corner rays: tan θ = √2·tan(half angle).
  const float tan_corner = std::sqrt(2.0f) * std::tan(half_angle);
  const float cos_corner = 1.0f / std::sqrt(1.0f + tan_corner * tan_corner);
  LightView result;
  result.kind = shared::DUO_SHADOW_2D;
  result.depth = fit_perspective_depth(light.position, forward, cos_corner, bounds, kShadowMinNearOverFar);
  const glm::mat4 view = glm::lookAt(light.position, light.position + forward, up_for(forward));
  result.view_projection = glm::perspective(2.0f * half_angle, 1.0f, result.depth.near, result.depth.far) * view;
  return result;
}

LightView cube(const Light& light, const Bounds3& bounds) {
  // GL's cube-map faces: the direction's major axis picks the face, and the
  // face's (s, t) run along these right and down-the-face axes, so each face is
  // rendered looking down its axis with the matching up vector
  // (OpenGL 4.5 core, §8.13, table 8.19).
  static const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  static const glm::vec3 ups[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
  LightView result;
  result.kind = shared::DUO_SHADOW_CUBE;
  result.depth = fit_cube_depth(light.position, bounds, kShadowMinNearOverFar);
  const glm::mat4 projection = glm::perspective(glm::radians(90.0f), 1.0f, result.depth.near, result.depth.far);
  for (int f = 0; f < 6; ++f)
    result.faces[std::size_t(f)] = projection * glm::lookAt(light.position, light.position + axes[f], ups[f]);
  return result;
}

// An area light is shadowed as the point at its centre (hard shadows; the
// emitter's own quad lies edge-on in every face there, so it casts nothing).
Light area_light(const Light& light) {
  Light centre = light;
  centre.position = area_light_centre(light);
  return centre;
}

}  // namespace

LightView fit_light_view(const Light& light, const Bounds3& bounds) {
  if (bounds.empty()) return {};
  switch (light.type) {
    case LightType::Directional: return directional(light, bounds);
    case LightType::Spot:
      if (light.outer_deg <= kMaxSpotHalfAngleDeg) return spot(light, bounds);
      return cube(light, bounds);
    case LightType::Area:  // a cosine lobe reaches 90° (and both sides when two-sided): a cube at the centre
      return cube(area_light(light), bounds);
    case LightType::Point: break;
  }
  return cube(light, bounds);
}

}  // namespace duo::raster
