// Direct lighting with hard shadows, the ray tracer's first integrator.
//
// Per pixel: one primary ray through the pixel centre (duo::PrimaryRays,
// the projection the rasterizer shares), then one shadow ray (rtcOccluded1) to
// every light, and the shared shading contract (common/shading) on the result:
//   diffuse:  Σ_lights lambert_direct(albedo, n, sample, visibility) + lambert_ambient(albedo, L_env)
//   mirror:   mirror_ambient(reflectance, L_env)   (reflected geometry comes later)
//   emissive: the material's radiance
// A miss sees the environment radiance; every other channel is 0 there.
//
// Shading normal: the mesh's vertex normals interpolated with Embree's
// barycentrics, normalized, and flipped to face the camera, as the rasterizer
// does with its interpolated normals.
//
// Visibility: 1 when the segment from the visible point to the light is free of
// geometry, else 0; 0 without a ray where the light cannot arrive at all
// (shading::light_reaches: facing away or outside a spot's cone), the same rule
// the rasterizer's lighting pass follows.
//
// Shadow rays start at the Wächter & Binder offset of the hit point along the
// geometric normal, flipped to the side the ray leaves, with a floor scaled by
// the triangle's size (raytrace/ray_offset.h explains why), and tnear = 0.
// Directional lights: towards -direction, tfar = ∞. Point and spot lights: the
// segment from the moved origin to the light, ending at (1 − 1e-4) of it
// (pbrt-v4's ShadowEpsilon), so geometry the light sits on does not shadow it and
// a hit exactly at tfar does not decide.
//
// Parameters: none yet.
#include "raytrace/integrators/direct.h"

#include <algorithm>
#include <cmath>

#include "common/image/channels.h"
#include "raytrace/ray_offset.h"

namespace duo::raytrace {
namespace {

constexpr float kShadowEpsilon = 1e-4f;  // relative shortening of shadow rays to point and spot lights

// What the integrator needs to know about a primary hit.
struct SurfacePoint {
  glm::vec3 p;   // interpolated from the triangle's vertices, world units
  glm::vec3 ng;  // unit geometric normal, either side
  glm::vec3 n;   // unit shading normal, facing the camera
  float extent;  // largest side of the triangle's bounding box, world units
};

SurfacePoint surface_point(const TriangleMesh& mesh, const embree::Hit& hit, glm::vec3 direction) {
  const glm::uvec3 tri = mesh.triangles[hit.primitive];
  const float w = 1.0f - hit.u - hit.v;
  const glm::vec3 v0 = mesh.positions[tri.x], v1 = mesh.positions[tri.y], v2 = mesh.positions[tri.z];
  SurfacePoint s;
  // The point from the vertices, not origin + t·direction: its error does not
  // grow with the distance to the camera, which the ray offset relies on.
  s.p = w * v0 + hit.u * v1 + hit.v * v2;
  s.ng = glm::normalize(hit.ng);
  s.extent = triangle_extent(v0, v1, v2);
  const glm::vec3 n = w * mesh.normals[tri.x] + hit.u * mesh.normals[tri.y] + hit.v * mesh.normals[tri.z];
  const float length = glm::length(n);
  s.n = length > 0.0f && std::isfinite(length) ? n / length : s.ng;  // opposing vertex normals can cancel
  if (glm::dot(s.n, direction) > 0.0f) s.n = -s.n;
  return s;
}

// The shadow ray from a surface point to a light.
embree::Ray shadow_ray(const shading::LightParams& light, const shading::LightSample& sample, const SurfacePoint& s) {
  // Off the surface on the side the ray leaves through.
  const glm::vec3 origin = offset_ray_origin(s.p, glm::dot(s.ng, sample.wi) >= 0.0f ? s.ng : -s.ng, s.extent);
  if (light.type == shading::DUO_LIGHT_DIRECTIONAL) return {origin, sample.wi, 0.0f, embree::kInfinity};
  // Aimed from the moved origin, not along the wi of p: a parallel ray would pass
  // the light at the offset's distance and could clip the surface it sits on.
  // The direction is left unnormalized, so t = 1 is the light (as pbrt-v4's SpawnRayTo).
  return {origin, light.position - origin, 0.0f, 1.0f - kShadowEpsilon};
}

void write3(std::span<float> out, const int (&index)[3], glm::vec3 value) {
  for (int k = 0; k < 3; ++k) out[index[k]] = value[k];
}

}  // namespace

DirectIntegrator::DirectIntegrator(const Scene& scene, const SceneBvh& bvh)
    : scene_(scene), bvh_(bvh), primary_rays_(scene.camera), layout_(channels::standard_layout(scene)) {
  for (const Light& light : scene.lights) lights_.push_back(shading::light_params(light));
}

void DirectIntegrator::render_pixel(int x, int y, std::span<float> out, RayCount& rays) const {
  std::fill(out.begin(), out.end(), 0.0f);
  const glm::vec3 environment = scene_.environment.radiance;

  const glm::vec3 direction = primary_rays_.direction(float(x) + 0.5f, float(y) + 0.5f);
  const embree::Hit hit = bvh_.bvh.intersect({scene_.camera.position, direction, 0.0f, embree::kInfinity});
  ++rays.primary;
  if (!hit.found()) {
    write3(out, layout_.beauty, environment);
    return;
  }

  const TriangleMesh& mesh = scene_.meshes[bvh_.mesh_of_geometry[hit.geometry]];
  const SurfacePoint surface = surface_point(mesh, hit, direction);
  out[layout_.depth] = hit.t;  // the direction is unit, so t is the distance
  write3(out, layout_.normal, surface.n);
  out[layout_.objectid] = float(mesh.object_id);

  const Material& material = scene_.materials[mesh.material];
  glm::vec3 beauty(0.0f);
  switch (material.type) {
    case MaterialType::Diffuse:
      write3(out, layout_.albedo, material.albedo);
      beauty = shading::lambert_ambient(material.albedo, environment);
      break;
    case MaterialType::Mirror:
      write3(out, layout_.albedo, material.reflectance);
      beauty = shading::mirror_ambient(material.reflectance, environment);
      break;
    case MaterialType::Emissive:
      beauty = material.radiance;
      break;
  }

  for (std::size_t i = 0; i < lights_.size(); ++i) {
    const shading::LightSample sample = shading::sample_light(lights_[i], surface.p);
    if (!shading::light_reaches(surface.n, sample)) continue;  // visibility stays 0, no ray
    const float visibility = bvh_.bvh.occluded(shadow_ray(lights_[i], sample, surface)) ? 0.0f : 1.0f;
    ++rays.shadow;
    out[layout_.visibility[i]] = visibility;
    if (material.type == MaterialType::Diffuse)
      beauty += shading::lambert_direct(material.albedo, surface.n, sample, visibility);
  }
  write3(out, layout_.beauty, beauty);
}

std::string DirectIntegrator::to_string() const {
  return "DirectIntegrator[primary + 1 shadow ray per light, " + std::to_string(lights_.size()) +
         " lights, Wächter-Binder origins with extent floor, watertight BVH]";
}

}  // namespace duo::raytrace
