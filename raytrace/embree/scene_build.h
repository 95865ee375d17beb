#pragma once
// The Embree BVH of a duo::Scene: one triangle geometry per TriangleMesh that has
// non-degenerate triangles, and the tables from Embree's ids back to the scene.
#include <cstdint>
#include <vector>

#include "common/scene/scene.h"
#include "raytrace/embree/device.h"

namespace duo::raytrace {

struct SceneBvh {
  embree::Bvh bvh;
  std::vector<std::uint32_t> mesh_of_geometry;  // geometry id → index into Scene::meshes
  // geometry id → (Embree primitive id → index into that mesh's triangles); empty
  // for a geometry that dropped nothing (the ids are then the same).
  std::vector<std::vector<std::uint32_t>> triangle_of_primitive;
  std::uint64_t degenerate_triangles = 0;  // zero-area triangles left out of the BVH

  std::uint32_t triangle(std::uint32_t geometry, std::uint32_t primitive) const {
    const std::vector<std::uint32_t>& map = triangle_of_primitive[geometry];
    return map.empty() ? primitive : map[primitive];
  }
};

// Validates what the integrators index (triangle indices, one normal per
// position, material index) and builds the BVH, dropping zero-area triangles
// (they cannot be hit, and a zero normal would poison shading). Throws
// InputError naming the mesh for an inconsistent one, RuntimeFailure on an
// Embree error. `robust`: RTC_SCENE_FLAG_ROBUST (see scene_build.cpp).
SceneBvh build_scene_bvh(embree::Device& device, const Scene& scene, bool robust = true);

}  // namespace duo::raytrace
