#include "raytrace/surface.h"

#include <cmath>

#include "common/util/error.h"
#include "raytrace/ray_offset.h"

namespace duo::raytrace {

OffsetRule OffsetRule::from_settings(Settings& settings) {
  const std::string value = settings.get<std::string>("raytrace.offset", "robust");
  if (value == "robust") return {};
  if (value.rfind("naive:", 0) == 0) {
    try {
      std::size_t used = 0;
      const float eps = std::stof(value.substr(6), &used);
      if (used == value.size() - 6 && eps >= 0.0f && std::isfinite(eps)) return {true, eps};
    } catch (const std::exception&) {
    }
  }
  throw InputError("--set raytrace.offset=" + value + ": expected robust or naive:EPS (EPS >= 0, world units)");
}

glm::vec3 OffsetRule::origin(glm::vec3 p, glm::vec3 n, float extent) const {
  return naive ? p + epsilon * n : offset_ray_origin(p, n, extent);
}

std::string OffsetRule::to_string() const {
  return naive ? "naive epsilon " + std::to_string(epsilon) : "Wächter-Binder origins with extent floor";
}

embree::Ray SurfacePoint::spawn(const OffsetRule& rule, glm::vec3 dir, float tfar) const {
  return {rule.origin(p, glm::dot(ng, dir) >= 0.0f ? ng : -ng, extent), dir, 0.0f, tfar};
}

embree::Ray SurfacePoint::spawn_to(const OffsetRule& rule, glm::vec3 target) const {
  // Aimed from the moved origin, not along the direction from p: a parallel ray
  // would pass the target at the offset's distance. The direction is left
  // unnormalized, so t = 1 is the target (as pbrt-v4's SpawnRayTo).
  const glm::vec3 origin = rule.origin(p, glm::dot(ng, target - p) >= 0.0f ? ng : -ng, extent);
  return {origin, target - origin, 0.0f, 1.0f - kShadowEpsilon};
}

SurfacePoint surface_point(const SceneBvh& bvh, const embree::Hit& hit, glm::vec3 direction) {
  SurfacePoint s;
  s.mesh = bvh.mesh_of_geometry[hit.geometry];
  const HitTriangle& tri = bvh.triangle(hit.geometry, hit.primitive);
  s.triangle = tri.index;
  const float w = 1.0f - hit.u - hit.v;
  // The point from the vertices, not origin + t·direction: its error does not
  // grow with the distance travelled, which the ray offset relies on.
  s.p = w * tri.p0 + hit.u * tri.p1 + hit.v * tri.p2;
  s.ng = glm::normalize(hit.ng);
  if (glm::dot(s.ng, direction) > 0.0f) s.ng = -s.ng;
  s.extent = tri.extent;
  const glm::vec3 n = w * tri.n0 + hit.u * tri.n1 + hit.v * tri.n2;
  const float length = glm::length(n);
  s.n = length > 0.0f && std::isfinite(length) ? n / length : s.ng;  // opposing vertex normals can cancel
  if (glm::dot(s.n, direction) > 0.0f) s.n = -s.n;
  return s;
}

}  // namespace duo::raytrace
