#include "raytrace/embree/scene_build.h"

#include <algorithm>
#include <span>
#include <string>
#include <vector>

#include "common/scene/mesh_check.h"
#include "raytrace/ray_offset.h"

namespace duo::raytrace {

SceneBvh build_scene_bvh(embree::Device& device, const Scene& scene, bool robust) {
  // Robust (watertight) traversal. The scene's quads are two triangles sharing a
  // diagonal, and boxes and spheres share edges; Embree's default test lets rays
  // slip through such edges (6 % of rays aimed exactly at one, embree_test),
  // which in the reference image is a background pixel in the middle of a wall:
  // a difference the rasterizer would be blamed for. Measured cost on the Cornell
  // box: primary rays 12.3 instead of 15.6 Mrays/s per core, the whole trace
  // ~15 % slower. A reference can pay that (setting raytrace.robust=false turns
  // it off, to measure what it buys).
  validate_meshes(scene);
  SceneBvh result{embree::Bvh(device, embree::BvhOptions{.robust = robust}), {}, {}, 0};
  for (std::uint32_t i = 0; i < scene.meshes.size(); ++i) {
    const TriangleMesh& mesh = scene.meshes[i];
    // Zero-area triangles (in float, as Embree sees them) are dropped. Each
    // kept triangle's plane error is raised to its vertex neighbours' (a
    // coplanar neighbour's error decides whether a ray leaving near their
    // shared edge finds it: ray_offset.h).
    std::vector<glm::uvec3> kept;
    std::vector<HitTriangle> records;
    records.reserve(mesh.triangles.size());
    std::vector<float> vertex_error(mesh.positions.size(), 0.0f);
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
      const glm::uvec3 tri = mesh.triangles[t];
      const glm::vec3 a = mesh.positions[tri.x], b = mesh.positions[tri.y], c = mesh.positions[tri.z];
      if (zero_area(a, b, c)) continue;
      kept.push_back(tri);
      const float error = plane_error(a, b, c);
      for (int k = 0; k < 3; ++k) vertex_error[tri[k]] = std::max(vertex_error[tri[k]], error);
      records.push_back({a, b, c, mesh.normals[tri.x], mesh.normals[tri.y], mesh.normals[tri.z], error, t});
    }
    for (std::size_t k = 0; k < kept.size(); ++k)
      records[k].plane_error =
          std::max({vertex_error[kept[k].x], vertex_error[kept[k].y], vertex_error[kept[k].z]});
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
