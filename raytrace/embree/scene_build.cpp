#include "raytrace/embree/scene_build.h"

#include <string>

#include "common/util/error.h"

namespace duo::raytrace {
namespace {

void validate(const Scene& scene, const TriangleMesh& mesh) {
  const std::string where = "mesh '" + mesh.name + "': ";
  if (mesh.normals.size() != mesh.positions.size())
    throw InputError(where + std::to_string(mesh.normals.size()) + " normals for " +
                     std::to_string(mesh.positions.size()) + " positions");
  if (mesh.material >= scene.materials.size())
    throw InputError(where + "material index " + std::to_string(mesh.material) + " out of range");
  for (const glm::uvec3& t : mesh.triangles)
    if (t.x >= mesh.positions.size() || t.y >= mesh.positions.size() || t.z >= mesh.positions.size())
      throw InputError(where + "triangle index out of range");
}

}  // namespace

SceneBvh build_scene_bvh(embree::Device& device, const Scene& scene) {
  // Robust (watertight) traversal. The scene's quads are two triangles sharing a
  // diagonal, and boxes and spheres share edges; Embree's default test lets rays
  // slip through such edges (6 % of rays aimed exactly at one, embree_test),
  // which in the reference image is a background pixel in the middle of a wall:
  // a difference the rasterizer would be blamed for. Measured cost on the Cornell
  // box: primary rays 12.3 instead of 15.6 Mrays/s per core, the whole trace
  // ~15 % slower. A reference can pay that.
  SceneBvh result{embree::Bvh(device, embree::BvhOptions{.robust = true}), {}};
  for (std::uint32_t i = 0; i < scene.meshes.size(); ++i) {
    const TriangleMesh& mesh = scene.meshes[i];
    validate(scene, mesh);
    if (mesh.triangles.empty()) continue;  // nothing to hit: no geometry, no table entry
    result.bvh.add_triangles(mesh.positions, mesh.triangles);
    result.mesh_of_geometry.push_back(i);
  }
  result.bvh.commit();
  return result;
}

}  // namespace duo::raytrace
