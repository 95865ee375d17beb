#include "raster/reflection/mirror_geometry.h"

#include <algorithm>
#include <cmath>

namespace duo::raster {

std::vector<Mirror> scene_mirrors(const Scene& scene) {
  const Bounds3 bounds = scene.bounds();
  const float tolerance = 1e-4f * std::max(glm::length(bounds.max - bounds.min), 1e-6f);
  std::vector<Mirror> mirrors;
  for (const TriangleMesh& mesh : scene.meshes) {
    if (mesh.area_light >= 0 || mesh.positions.empty()) continue;
    const Material& material = scene.materials[mesh.material];
    if (material.type != MaterialType::Mirror) continue;
    Mirror m{mesh.object_id, mesh.name, material.reflectance, mesh.bounds().center()};
    // The area-weighted (Newell) normal through the area-weighted centroid.
    glm::dvec3 normal(0.0), centroid(0.0);
    double area = 0.0;
    for (const glm::uvec3& t : mesh.triangles) {
      const glm::dvec3 a(mesh.positions[t.x]), b(mesh.positions[t.y]), c(mesh.positions[t.z]);
      const glm::dvec3 cross = glm::cross(b - a, c - a);
      normal += cross;
      centroid += 0.5 * glm::length(cross) * (a + b + c) / 3.0;
      area += 0.5 * glm::length(cross);
    }
    if (area > 0.0 && glm::length(normal) > 0.0) {
      const glm::vec3 n(glm::normalize(normal));
      m.plane = glm::vec4(n, -glm::dot(n, glm::vec3(centroid / area)));
      m.planar = std::all_of(mesh.positions.begin(), mesh.positions.end(),
                             [&](glm::vec3 p) { return std::abs(glm::dot(n, p) + m.plane.w) <= tolerance; });
    }
    mirrors.push_back(m);
  }
  return mirrors;
}

glm::mat4 mirror_matrix(glm::vec4 plane) {
  // GLM is column-major: M[c][r] = δ_rc − 2 n_r P_c, P = (n, d).
  return glm::mat4(1.0f) - 2.0f * glm::outerProduct(glm::vec4(glm::vec3(plane), 0.0f), plane);
}

}  // namespace duo::raster
