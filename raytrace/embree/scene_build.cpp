#include "raytrace/embree/scene_build.h"

#include <span>
#include <string>
#include <vector>

#include "common/util/error.h"
#include "raytrace/ray_offset.h"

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

SceneBvh build_scene_bvh(embree::Device& device, const Scene& scene, bool robust) {
  // Robust (watertight) traversal. The scene's quads are two triangles sharing a
  // diagonal, and boxes and spheres share edges; Embree's default test lets rays
  // slip through such edges (6 % of rays aimed exactly at one, embree_test),
  // which in the reference image is a background pixel in the middle of a wall:
  // a difference the rasterizer would be blamed for. Measured cost on the Cornell
  // box: primary rays 12.3 instead of 15.6 Mrays/s per core, the whole trace
  // ~15 % slower. A reference can pay that (setting raytrace.robust=false turns
  // it off, to measure what it buys).
  SceneBvh result{embree::Bvh(device, embree::BvhOptions{.robust = robust}), {}, {}, 0};
  for (std::uint32_t i = 0; i < scene.meshes.size(); ++i) {
    const TriangleMesh& mesh = scene.meshes[i];
    validate(scene, mesh);
    // Zero-area triangles (in float, as Embree sees them) are dropped.
    std::vector<glm::uvec3> kept;
    std::vector<HitTriangle> records;
    records.reserve(mesh.triangles.size());
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
      const glm::uvec3 tri = mesh.triangles[t];
      const glm::vec3 a = mesh.positions[tri.x], b = mesh.positions[tri.y], c = mesh.positions[tri.z];
      const glm::vec3 n = glm::cross(b - a, c - a);
      if (n.x == 0.0f && n.y == 0.0f && n.z == 0.0f) continue;
      kept.push_back(tri);
      records.push_back({a, b, c, mesh.normals[tri.x], mesh.normals[tri.y], mesh.normals[tri.z],
                         triangle_extent(a, b, c), t});
    }
    result.degenerate_triangles += mesh.triangles.size() - kept.size();
    if (kept.empty()) continue;  // nothing to hit: no geometry, no table entry
    const bool dropped = kept.size() != mesh.triangles.size();
    result.bvh.add_triangles(mesh.positions, dropped ? std::span<const glm::uvec3>(kept) : mesh.triangles);
    result.mesh_of_geometry.push_back(i);
    result.triangles.push_back(std::move(records));
  }
  result.bvh.commit();
  return result;
}

}  // namespace duo::raytrace
