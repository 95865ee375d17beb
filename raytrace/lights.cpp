#include "raytrace/lights.h"

#include <algorithm>
#include <cmath>

#include "common/scene/texture_lookup.h"
#include "raytrace/float_mode.h"
#include "raytrace/sampling/sampling.h"

namespace duo::raytrace {

SceneLights::SceneLights(const Scene& scene) : scene_(scene) {
  // An RAII guard (cppcheck cannot see _mm_setcsr): constructing it is its use.
  // cppcheck-suppress unusedVariable
  ScopedFlushDenormals flush;  // the normals as the tiles would compute them
  for (const Light& light : scene.lights) {
    lights_.push_back(shading::light_params(light));
    Emitter e;
    if (light.type == LightType::Area && light.mesh >= 0 && std::size_t(light.mesh) < scene.meshes.size()) {
      const TriangleMesh& mesh = scene.meshes[std::size_t(light.mesh)];
      const Material& material = scene.materials[mesh.material];
      const bool mapped = material.emissive_map && mesh.uvs.size() == mesh.positions.size();
      if (mapped) e.material = &material;
      double total = 0.0;
      for (const glm::uvec3& t : mesh.triangles) {
        const glm::vec3 v0 = mesh.positions[t.x], v1 = mesh.positions[t.y], v2 = mesh.positions[t.z];
        const glm::vec3 cross = glm::cross(v1 - v0, v2 - v0);
        const float twice = glm::length(cross);
        if (!(twice > 0.0f)) continue;
        e.triangles.push_back({v0, v1, v2, cross / twice});
        if (mapped) {
          EmitterTriangle& added = e.triangles.back();
          added.uv0 = mesh.uvs[t.x], added.uv1 = mesh.uvs[t.y], added.uv2 = mesh.uvs[t.z];
        }
        total += 0.5 * double(twice);
        e.cdf.push_back(float(total));
      }
      for (float& c : e.cdf) c = float(c / total);
      if (!e.cdf.empty()) e.cdf.back() = 1.0f;
      e.area = float(total);
    }
    emitters_.push_back(std::move(e));
  }
}

float SceneLights::emission_cosine(std::size_t i, glm::vec3 ng, glm::vec3 out) const {
  const Light& light = scene_.lights[i];
  const float cosine = glm::dot(light.flat ? light.direction : ng, out);
  return light.two_sided ? std::fabs(cosine) : cosine;
}

bool SceneLights::is_hard(std::size_t i) const {
  const Light& light = scene_.lights[i];
  switch (light.type) {
    case LightType::Directional: return !(light.angular_radius_deg > 0.0f);
    case LightType::Spot:
    case LightType::Point: return !(light.radius > 0.0f);
    case LightType::Area: return false;
  }
  return true;
}

shading::LightSample SceneLights::centre_sample(std::size_t i, glm::vec3 p) const {
  return shading::sample_light(lights_[i], p);
}

LightArrival SceneLights::sample(std::size_t i, glm::vec3 p, glm::vec2 u) const {
  const Light& light = scene_.lights[i];
  LightArrival a;
  if (light.type == LightType::Area) {
    const Emitter& e = emitters_[i];
    if (!(e.area > 0.0f)) return a;
    // One triangle by area (u.x, reused within its interval), a uniform point on it.
    const auto it = std::upper_bound(e.cdf.begin(), e.cdf.end(), u.x);
    const std::size_t k = std::min<std::size_t>(std::size_t(it - e.cdf.begin()), e.cdf.size() - 1);
    const float low = k ? e.cdf[k - 1] : 0.0f;
    u.x = std::min((u.x - low) / std::max(e.cdf[k] - low, 1e-30f), 0x1.fffffep-1f);
    const EmitterTriangle& tri = e.triangles[k];
    const glm::vec2 b = uniform_triangle(u);
    const glm::vec3 y = (1.0f - b.x - b.y) * tri.v0 + b.x * tri.v1 + b.y * tri.v2;
    const glm::vec3 to = y - p;
    const float d2 = glm::dot(to, to);
    if (!(d2 > 0.0f)) return a;
    a.wi = to / std::sqrt(d2);
    const float cos_light = emission_cosine(i, tri.ng, -a.wi);
    if (!(cos_light > 0.0f)) return a;
    a.valid = true;
    a.target = y;
    a.pdf = d2 / (cos_light * e.area);
    // A mapped emitter's radiance at the sampled point; uniform sampling by
    // area stays unbiased for it (the light's own radiance is the map's mean).
    const glm::vec3 radiance =
        e.material ? e.material->radiance *
                         glm::vec3(texture_lookup(e.material->emissive_map,
                                                  (1.0f - b.x - b.y) * tri.uv0 + b.x * tri.uv1 + b.y * tri.uv2, true))
                   : light.radiance;
    a.weight = radiance / a.pdf;
    return a;
  }
  const shading::LightSample centre = shading::sample_light(lights_[i], p);
  if (light.type == LightType::Spot && centre.cone <= 0.0f) return a;  // outside the cone: nothing arrives
  if (is_hard(i)) {
    a.valid = true;
    a.wi = centre.wi;
    a.infinite = light.type == LightType::Directional;
    a.target = light.position;
    a.weight = centre.irradiance;
    return a;
  }
  if (light.type == LightType::Directional) {
    const float alpha = glm::radians(std::min(light.angular_radius_deg, 90.0f));
    const float cos_max = std::cos(alpha), sin_max = std::sin(alpha);
    a.valid = true;
    a.infinite = true;
    a.wi = glm::normalize(Frame(centre.wi).to_world(uniform_cone(u, cos_max)));
    a.pdf = uniform_cone_pdf(cos_max);
    a.weight = light.irradiance / (kPi * sin_max * sin_max) / a.pdf;
    return a;
  }
  // Sphere of radius r: uniform in the cone it subtends; the spot's falloff is
  // taken at its centre (centre.irradiance carries it).
  const float d = centre.distance, r = light.radius;
  if (!(d > r)) {  // inside the sphere: as a point at the centre
    a.valid = true;
    a.wi = centre.wi;
    a.target = light.position;
    a.weight = centre.irradiance;
    return a;
  }
  const float sin2 = (r / d) * (r / d);
  const float cos_max = std::sqrt(std::max(0.0f, 1.0f - sin2));
  const glm::vec3 local = uniform_cone(u, cos_max);
  a.wi = glm::normalize(Frame(centre.wi).to_world(local));
  // Distance to the near side of the sphere along wi.
  const float b = d * local.z, disc = r * r - d * d * (1.0f - local.z * local.z);
  const float t = b - std::sqrt(std::max(0.0f, disc));
  a.valid = true;
  a.target = p + t * a.wi;
  a.pdf = uniform_cone_pdf(cos_max);
  a.weight = centre.irradiance * (d * d) / (kPi * r * r) / a.pdf;  // radiance I·falloff/(πr²), over the pdf
  return a;
}

AreaHit SceneLights::area_hit(std::size_t i, const embree::Ray& ray, float t, glm::vec3 ng, glm::vec3 radiance) const {
  AreaHit hit;
  const float cos_light = emission_cosine(i, ng, -ray.direction);
  if (!(emitters_[i].area > 0.0f) || !(cos_light > 0.0f)) return hit;  // the back of a one-sided light
  hit.light = int(i);
  hit.t = t;
  hit.radiance = radiance;
  hit.pdf = t * t / (cos_light * emitters_[i].area);  // the direction is unit: t is the distance
  return hit;
}

}  // namespace duo::raytrace
