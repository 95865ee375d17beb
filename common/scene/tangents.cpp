#include "common/scene/tangents.h"

#include <algorithm>
#include <cmath>

namespace duo {
namespace {

// Any unit vector orthogonal to unit n (Duff et al., "Building an Orthonormal
// Basis, Revisited", JCGT 2017).
glm::vec3 any_tangent(glm::vec3 n) {
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z), b = n.x * n.y * a;
  return {1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x};
}

}  // namespace

void generate_tangents(TriangleMesh& mesh) {
  std::vector<glm::vec3> du(mesh.positions.size(), glm::vec3(0.0f)), dv(mesh.positions.size(), glm::vec3(0.0f));
  for (const glm::uvec3 t : mesh.triangles) {
    const glm::vec3 e1 = mesh.positions[t.y] - mesh.positions[t.x], e2 = mesh.positions[t.z] - mesh.positions[t.x];
    const glm::vec2 d1 = mesh.uvs[t.y] - mesh.uvs[t.x], d2 = mesh.uvs[t.z] - mesh.uvs[t.x];
    const float det = d1.x * d2.y - d2.x * d1.y;
    if (!(std::abs(det) > 0.0f) || !std::isfinite(det)) continue;
    const glm::vec3 pu = (e1 * d2.y - e2 * d1.y) / det, pv = (e2 * d1.x - e1 * d2.x) / det;
    // Per corner, as MikkTSpace: ∂p/∂u and ∂p/∂v in the plane of the
    // corner's normal, unit, weighted by the corner's angle.
    const std::uint32_t corner[3] = {t.x, t.y, t.z};
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = corner[k];
      const glm::vec3 a = mesh.positions[corner[(k + 1) % 3]] - mesh.positions[v];
      const glm::vec3 b = mesh.positions[corner[(k + 2) % 3]] - mesh.positions[v];
      const float la = glm::length(a), lb = glm::length(b);
      if (!(la > 0.0f && lb > 0.0f)) continue;
      const float angle = std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0f, 1.0f));
      const glm::vec3 n = mesh.normals[v];
      const glm::vec3 tu = pu - n * glm::dot(n, pu), tv = pv - n * glm::dot(n, pv);
      const float lu = glm::length(tu), lv = glm::length(tv);
      if (lu > 0.0f && std::isfinite(lu)) du[v] += angle / lu * tu;
      if (lv > 0.0f && std::isfinite(lv)) dv[v] += angle / lv * tv;
    }
  }
  mesh.tangents.resize(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3 n = mesh.normals[i];
    glm::vec3 t = du[i] - n * glm::dot(n, du[i]);
    const float length = glm::length(t);
    t = length > 1e-20f && std::isfinite(length) ? t / length : any_tangent(n);
    // A normal map's +y points up the image (glTF 2.0 §3.9.3), against v (0 at the top).
    const float w = glm::dot(glm::cross(n, t), -dv[i]) < 0.0f ? -1.0f : 1.0f;
    mesh.tangents[i] = glm::vec4(t, w);
  }
}

void add_missing_tangents(Scene& scene) {
  for (TriangleMesh& mesh : scene.meshes)
    if (scene.materials[mesh.material].normal_map && mesh.tangents.empty() && mesh.uvs.size() == mesh.positions.size())
      generate_tangents(mesh);
}

}  // namespace duo
