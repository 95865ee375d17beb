#include "raytrace/lights.h"

#include <algorithm>
#include <cmath>

#include "raytrace/float_mode.h"
#include "raytrace/sampling/sampling.h"

namespace duo::raytrace {

SceneLights::SceneLights(const Scene& scene) : scene_(scene) {
  for (const Light& light : scene.lights) {
    lights_.push_back(shading::light_params(light));
    Quad q{};
    if (light.type == LightType::Area) {
      for (int k = 0; k < 4; ++k) q.c[k] = light.corners[k];
      const glm::vec3 cross = glm::cross(q.c[2] - q.c[0], q.c[3] - q.c[1]);
      q.normal = glm::length(cross) > 0.0f ? glm::normalize(cross) : glm::vec3(0.0f);
      q.area0 = 0.5f * glm::length(glm::cross(q.c[1] - q.c[0], q.c[2] - q.c[0]));
      q.area = q.area0 + 0.5f * glm::length(glm::cross(q.c[2] - q.c[0], q.c[3] - q.c[0]));
    }
    quads_.push_back(q);
  }
  double total = 0.0;
  mesh_first_.assign(scene.meshes.size(), std::size_t(-1));
  for (std::uint32_t m = 0; m < scene.meshes.size(); ++m) {
    const TriangleMesh& mesh = scene.meshes[m];
    if (mesh.material >= scene.materials.size()) continue;  // the BVH build rejects it
    const Material& material = scene.materials[mesh.material];
    if (material.type != MaterialType::Emissive || !(luminance(material.radiance) > 0.0f)) continue;
    if (mesh.area_light >= 0) continue;  // sampled as its light
    mesh_first_[m] = emissive_.size();
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
      const glm::uvec3 tri = mesh.triangles[t];
      const float area = 0.5f * glm::length(glm::cross(mesh.positions[tri.y] - mesh.positions[tri.x],
                                                       mesh.positions[tri.z] - mesh.positions[tri.x]));
      const glm::vec3 v0 = mesh.positions[tri.x], v1 = mesh.positions[tri.y], v2 = mesh.positions[tri.z];
      glm::vec3 ng;
      {
        // An RAII guard (cppcheck cannot see _mm_setcsr): constructing it is its use.
        // cppcheck-suppress unusedVariable
        ScopedFlushDenormals flush;  // the float mode of the tiles that used to compute it per sample
        ng = glm::normalize(glm::cross(v1 - v0, v2 - v0));
      }
      emissive_.push_back({m, t, area, material.radiance, v0, v1, v2, ng});
      total += double(area) * luminance(material.radiance);
      emissive_cdf_.push_back(float(total));
    }
  }
  if (total > 0.0) {
    for (float& c : emissive_cdf_) c = float(c / total);
    emissive_cdf_.back() = 1.0f;
  } else {
    emissive_.clear();
    emissive_cdf_.clear();
  }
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
    const Quad& q = quads_[i];
    if (!(q.area > 0.0f)) return a;
    const bool first = u.x * q.area < q.area0;
    u.x = first ? u.x * q.area / q.area0 : (u.x * q.area - q.area0) / (q.area - q.area0);
    u.x = std::min(u.x, 0x1.fffffep-1f);
    const glm::vec2 b = uniform_triangle(u);
    const glm::vec3 c1 = first ? q.c[1] : q.c[2], c2 = first ? q.c[2] : q.c[3];
    const glm::vec3 y = (1.0f - b.x - b.y) * q.c[0] + b.x * c1 + b.y * c2;
    const glm::vec3 to = y - p;
    const float d2 = glm::dot(to, to);
    if (!(d2 > 0.0f)) return a;
    a.wi = to / std::sqrt(d2);
    const float cos_light = -glm::dot(q.normal, a.wi);
    if (!(cos_light > 0.0f) && !(light.two_sided && cos_light < 0.0f)) return a;
    a.valid = true;
    a.target = y;
    a.pdf = d2 / (std::fabs(cos_light) * q.area);
    a.weight = light.radiance / a.pdf;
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

LightArrival SceneLights::sample_emissive(glm::vec3 p, float u_select, glm::vec2 u) const {
  LightArrival a;
  const auto it = std::upper_bound(emissive_cdf_.begin(), emissive_cdf_.end(), u_select);
  const std::size_t k = std::min<std::size_t>(std::size_t(it - emissive_cdf_.begin()), emissive_.size() - 1);
  const Emissive& e = emissive_[k];
  const float p_select = emissive_cdf_[k] - (k ? emissive_cdf_[k - 1] : 0.0f);
  if (!(p_select > 0.0f) || !(e.area > 0.0f)) return a;
  const glm::vec2 b = uniform_triangle(u);
  const glm::vec3 y = (1.0f - b.x - b.y) * e.v0 + b.x * e.v1 + b.y * e.v2;
  const glm::vec3& ng = e.ng;
  const glm::vec3 to = y - p;
  const float d2 = glm::dot(to, to);
  if (!(d2 > 0.0f)) return a;
  a.wi = to / std::sqrt(d2);
  const float cos_light = std::fabs(glm::dot(ng, a.wi));
  if (!(cos_light > 0.0f)) return a;
  a.valid = true;
  a.target = y;
  a.pdf = p_select * d2 / (cos_light * e.area);
  a.weight = e.radiance / a.pdf;
  return a;
}

float SceneLights::emissive_pdf(std::uint32_t mesh, std::uint32_t triangle, glm::vec3 from, glm::vec3 hit,
                                glm::vec3 ng) const {
  if (emissive_.empty() || mesh_first_[mesh] == std::size_t(-1)) return 0.0f;
  const std::size_t k = mesh_first_[mesh] + triangle;
  const float p_select = emissive_cdf_[k] - (k ? emissive_cdf_[k - 1] : 0.0f);
  const glm::vec3 to = hit - from;
  const float d2 = glm::dot(to, to);
  const float cos_light = std::fabs(glm::dot(ng, to)) / std::sqrt(d2);
  if (!(cos_light > 0.0f) || !(emissive_[k].area > 0.0f)) return 0.0f;
  return p_select * d2 / (cos_light * emissive_[k].area);
}

AreaHit SceneLights::area_hit(std::size_t i, const embree::Ray& ray, float t) const {
  AreaHit hit;
  const Light& light = scene_.lights[i];
  const Quad& q = quads_[i];
  const float cos_light = -glm::dot(q.normal, ray.direction);
  if (!(q.area > 0.0f) || (!(cos_light > 0.0f) && !(light.two_sided && cos_light < 0.0f))) return hit;  // the back
  hit.light = int(i);
  hit.t = t;
  hit.radiance = light.radiance;
  hit.pdf = t * t / (std::fabs(cos_light) * q.area);  // the direction is unit: t is the distance
  return hit;
}

}  // namespace duo::raytrace
