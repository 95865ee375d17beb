#include "common/scene/mesh_check.h"

#include <cmath>
#include <string>

#include "common/util/error.h"

namespace duo {
namespace {

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string text(glm::vec3 v) {
  return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

}  // namespace

void validate_meshes(const Scene& scene) {
  const std::string file = scene.source.empty() ? std::string("scene") : scene.source.string();
  for (const TriangleMesh& mesh : scene.meshes) {
    const std::string where = file + ": shape '" + mesh.name + "' ";
    if (mesh.normals.size() != mesh.positions.size())
      throw InputError(where + "has " + std::to_string(mesh.normals.size()) + " normals for " +
                       std::to_string(mesh.positions.size()) + " positions");
    if (mesh.material >= scene.materials.size())
      throw InputError(where + "uses material " + std::to_string(mesh.material) + " of " +
                       std::to_string(scene.materials.size()));
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      if (!finite(mesh.positions[i]))
        throw InputError(where + "vertex " + std::to_string(i) + " is not finite: position " + text(mesh.positions[i]));
      if (!finite(mesh.normals[i]))
        throw InputError(where + "vertex " + std::to_string(i) + " is not finite: normal " + text(mesh.normals[i]));
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      if (glm::any(glm::greaterThanEqual(mesh.triangles[t], glm::uvec3(std::uint32_t(mesh.positions.size())))))
        throw InputError(where + "triangle " + std::to_string(t) + " has an index out of range (" +
                         std::to_string(mesh.positions.size()) + " vertices)");
  }
}

}  // namespace duo
