#pragma once
// What every integrator needs about surfaces: the visible point of a hit, how a
// secondary ray leaves it (raytrace.offset), and the environment seen on a miss.
#include <string>

#include <glm/glm.hpp>

#include "common/scene/environment.h"
#include "common/scene/scene.h"
#include "common/util/setting_spec.h"
#include "common/util/settings.h"
#include "raytrace/embree/device.h"
#include "raytrace/embree/scene_build.h"
#include "raytrace/ray_offset.h"

namespace duo::raytrace {

inline constexpr float kShadowEpsilon = 1e-4f;  // relative shortening of shadow rays that end at a point

// How secondary rays leave a surface. Setting raytrace.offset: "robust" (default,
// raytrace/ray_offset.h: the hit point's error bound plus Embree's) or "naive:EPS",
// origin = p + EPS·n (world units), the classic fixed epsilon, kept to measure
// what the robust offset buys.
struct OffsetRule {
  bool naive = false;
  float epsilon = 0.0f;  // naive: world units along n

  static OffsetRule from_settings(Settings& settings);  // [raytrace.offset]
  static SettingSpec setting();
  // The origin of a ray leaving p; `n` is the unit geometric normal flipped to the
  // side the ray leaves through, `lift` the robust distance along it (world units).
  // Inline: every secondary and shadow ray of every integrator starts here.
  glm::vec3 origin(glm::vec3 p, glm::vec3 n, float lift) const {
    return naive ? p + epsilon * n : offset_ray_origin(p, n, lift);
  }
  std::string to_string() const;
};

// The visible point of a hit.
struct SurfacePoint {
  glm::vec3 p;        // interpolated from the triangle's vertices, world units
  glm::vec3 ng;       // unit geometric normal, flipped to the side the ray came from
  glm::vec3 n;        // unit shading normal, flipped to the side the ray came from
  float lift;         // world units along ±ng: p's interpolation error plus the triangle's plane error (ray_offset.h)
  std::uint32_t mesh;      // index into Scene::meshes
  std::uint32_t triangle;  // index into that mesh's triangles

  // A ray leaving the surface along unit `dir` (to infinity, or to tfar).
  embree::Ray spawn(const OffsetRule& rule, glm::vec3 dir, float tfar = embree::kInfinity) const {
    return {rule.origin(p, glm::dot(ng, dir) >= 0.0f ? ng : -ng, lift), dir, 0.0f, tfar};
  }
  // The segment from the surface to `target`, ending at (1 − kShadowEpsilon) of it.
  // Aimed from the moved origin, not along the direction from p: a parallel ray
  // would pass the target at the offset's distance. The direction is left
  // unnormalized, so t = 1 is the target (as pbrt-v4's SpawnRayTo).
  embree::Ray spawn_to(const OffsetRule& rule, glm::vec3 target) const {
    const glm::vec3 origin = rule.origin(p, glm::dot(ng, target - p) >= 0.0f ? ng : -ng, lift);
    return {origin, target - origin, 0.0f, 1.0f - kShadowEpsilon};
  }
};

// The perfect mirror reflection of unit direction d about unit normal n.
inline glm::vec3 mirror_direction(glm::vec3 d, glm::vec3 n) { return glm::normalize(d - 2.0f * glm::dot(d, n) * n); }

SurfacePoint surface_point(const SceneBvh& bvh, const embree::Hit& hit, glm::vec3 direction);

// The material at s, the point of `hit` seen along `direction`, with its
// texture maps applied at the hit's uv (common/scene/texture_lookup.h: level
// 0, the sampler's magnification filter: the aa strata filter the rest). A
// normal map bends s.n (before it is turned towards the ray, as the
// rasterizer's G-buffer does).
SurfaceMaterial material_at(const Scene& scene, const embree::Hit& hit, glm::vec3 direction, SurfacePoint& s);

// Radiance from the environment along unit `dir` (common/scene/environment.h:
// constant, equirect, sky), seen by rays that miss.
inline glm::vec3 environment_radiance(const Scene& scene, glm::vec3 dir) {
  return duo::environment_radiance(scene.environment, dir);
}
// The shading contract's ambient L for the Whitted integrator: the constant
// radiance, or the environment's mean radiance for the others.
inline glm::vec3 ambient_radiance(const Scene& scene) { return environment_mean_radiance(scene.environment); }

}  // namespace duo::raytrace
