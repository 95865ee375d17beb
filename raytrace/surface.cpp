#include "raytrace/surface.h"

#include <cmath>

#include "common/scene/texture_lookup.h"
#include "common/shading/shading.h"
#include "common/util/error.h"

namespace duo::raytrace {

SettingSpec OffsetRule::setting() {
  return {.key = "raytrace.offset", .type = SettingSpec::Type::Text, .fallback = "robust",
          .accepts = "robust or naive:EPS (EPS ≥ 0, world units)",
          .doc = "secondary ray origins: robust (interpolation error + Embree's plane error) or a fixed epsilon along n"};
}

OffsetRule OffsetRule::from_settings(Settings& settings) {
  const std::string value = read_setting(settings, setting()).get<std::string>();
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

std::string OffsetRule::to_string() const {
  return naive ? "naive epsilon " + std::to_string(epsilon) : "robust origins (interpolation error + Embree plane error)";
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
  s.lift = interpolation_error({w, hit.u, hit.v}, tri.p0, tri.p1, tri.p2, s.ng) + tri.plane_error;
  const glm::vec3 n = w * tri.n0 + hit.u * tri.n1 + hit.v * tri.n2;
  const float length = glm::length(n);
  s.n = length > 0.0f && std::isfinite(length) ? n / length : s.ng;  // opposing vertex normals can cancel
  if (glm::dot(s.n, direction) > 0.0f) s.n = -s.n;
  return s;
}

SurfaceMaterial material_at(const Scene& scene, const embree::Hit& hit, glm::vec3 direction, SurfacePoint& s) {
  const TriangleMesh& mesh = scene.meshes[s.mesh];
  const Material& material = scene.materials[mesh.material];
  if (!material.textured()) return material;
  const glm::uvec3 t = mesh.triangles[s.triangle];
  const glm::vec3 b(1.0f - hit.u - hit.v, hit.u, hit.v);
  const glm::vec2 uv = b.x * mesh.uvs[t.x] + b.y * mesh.uvs[t.y] + b.z * mesh.uvs[t.z];
  if (material.normal_map) {
    const glm::vec3 n = b.x * mesh.normals[t.x] + b.y * mesh.normals[t.y] + b.z * mesh.normals[t.z];
    const glm::vec4 tangent = b.x * mesh.tangents[t.x] + b.y * mesh.tangents[t.y] + b.z * mesh.tangents[t.z];
    const float length = glm::length(n);
    if (length > 0.0f && std::isfinite(length)) {
      const glm::vec3 texel(texture_lookup(material.normal_map, uv, false));
      const glm::vec3 bent = shading::normal_from_map(n / length, tangent, texel, material.normal_map.scale);
      s.n = glm::dot(bent, direction) > 0.0f ? -bent : bent;
    }
  }
  return surface_material(material, uv);
}

}  // namespace duo::raytrace
