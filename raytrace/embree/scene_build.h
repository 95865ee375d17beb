#pragma once
// The Embree BVH of a duo::Scene: one triangle geometry per TriangleMesh that has
// non-degenerate triangles, and the tables from Embree's ids back to the scene.
#include <cstdint>
#include <vector>

#include "common/scene/scene.h"
#include "raytrace/embree/device.h"

namespace duo::raytrace {

// What shading a hit reads about its triangle, copied out of the mesh so that
// one hit touches one or two cache lines instead of the index, three positions
// and three normals scattered over the mesh's arrays (80 bytes per triangle).
struct HitTriangle {
  glm::vec3 p0, p1, p2;  // world-space vertices
  glm::vec3 n0, n1, n2;  // vertex normals
  float plane_error;     // world units: the largest ray_offset.h plane_error of the triangles sharing a vertex with it
  std::uint32_t index;   // into the mesh's triangles
};

struct SceneBvh {
  embree::Bvh bvh;
  std::vector<std::uint32_t> mesh_of_geometry;  // geometry id → index into Scene::meshes
  std::vector<std::vector<HitTriangle>> triangles;  // geometry id → Embree primitive id → its triangle
  std::uint64_t degenerate_triangles = 0;  // zero-area triangles left out of the BVH

  const HitTriangle& triangle(std::uint32_t geometry, std::uint32_t primitive) const {
    return triangles[geometry][primitive];
  }
};

// Validates what the integrators index (triangle indices, one normal per
// position, material index) and builds the BVH, dropping zero-area triangles
// (they cannot be hit, and a zero normal would poison shading). Throws
// InputError naming the mesh for an inconsistent one, RuntimeFailure on an
// Embree error. `robust`: RTC_SCENE_FLAG_ROBUST (see scene_build.cpp).
SceneBvh build_scene_bvh(embree::Device& device, const Scene& scene, bool robust = true);

}  // namespace duo::raytrace
