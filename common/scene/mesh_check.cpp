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
  for (const Light& light : scene.lights)
    if (light.type == LightType::Area &&
        (light.mesh < 0 || std::size_t(light.mesh) >= scene.meshes.size() ||
         scene.meshes[std::size_t(light.mesh)].area_light != std::int32_t(&light - scene.lights.data())))
      throw InputError(file + ": area light '" + light.name + "' has no emitting mesh (add_emitter_lights gives it one)");
  for (const TriangleMesh& mesh : scene.meshes) {
    const std::string where = file + ": shape '" + mesh.name + "' ";
    if (mesh.normals.size() != mesh.positions.size())
      throw InputError(where + "has " + std::to_string(mesh.normals.size()) + " normals for " +
                       std::to_string(mesh.positions.size()) + " positions");
    if (mesh.material >= scene.materials.size())
      throw InputError(where + "uses material " + std::to_string(mesh.material) + " of " +
                       std::to_string(scene.materials.size()));
    if (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size())
      throw InputError(where + "has " + std::to_string(mesh.uvs.size()) + " texture coordinates for " +
                       std::to_string(mesh.positions.size()) + " positions");
    if (!mesh.tangents.empty() && mesh.tangents.size() != mesh.positions.size())
      throw InputError(where + "has " + std::to_string(mesh.tangents.size()) + " tangents for " +
                       std::to_string(mesh.positions.size()) + " positions");
    const Material& material = scene.materials[mesh.material];
    if (material.textured() && mesh.uvs.empty())
      throw InputError(where + "has no texture coordinates for the texture maps of material '" + material.name + "'");
    if (material.normal_map && mesh.tangents.empty())
      throw InputError(where + "has no tangents for the normal map of material '" + material.name +
                       "' (add_missing_tangents makes them)");
    for (std::size_t i = 0; i < mesh.uvs.size(); ++i)
      if (!std::isfinite(mesh.uvs[i].x) || !std::isfinite(mesh.uvs[i].y))
        throw InputError(where + "vertex " + std::to_string(i) + " has a texture coordinate that is not finite");
    for (std::size_t i = 0; i < mesh.tangents.size(); ++i)
      if (!finite(glm::vec3(mesh.tangents[i])) || !std::isfinite(mesh.tangents[i].w))
        throw InputError(where + "vertex " + std::to_string(i) + " has a tangent that is not finite");
    // Every emitter is a light (common/scene/area_light.h), so every backend lights the scene with it.
    const bool emissive = scene.materials[mesh.material].type == MaterialType::Emissive;
    const bool light = mesh.area_light >= 0 && std::size_t(mesh.area_light) < scene.lights.size() &&
                       scene.lights[std::size_t(mesh.area_light)].mesh == std::int32_t(&mesh - scene.meshes.data());
    if (emissive != light)
      throw InputError(where + (emissive ? "is emissive but no area light (add_emitter_lights makes it one)"
                                         : "names area light " + std::to_string(mesh.area_light) +
                                               ", which is not an emitter of this mesh"));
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
