#pragma once
// The Embree BVH of a duo::Scene: one triangle geometry per TriangleMesh that has
// triangles, and the table from Embree's geometry id back to the mesh.
#include <cstdint>
#include <vector>

#include "common/scene/scene.h"
#include "raytrace/embree/device.h"

namespace duo::raytrace {

struct SceneBvh {
  embree::Bvh bvh;
  std::vector<std::uint32_t> mesh_of_geometry;  // geometry id → index into Scene::meshes
};

// Validates what the integrators index (triangle indices, one normal per
// position, material index) and builds the BVH. Throws InputError naming the
// mesh for an inconsistent one, RuntimeFailure on an Embree error.
SceneBvh build_scene_bvh(embree::Device& device, const Scene& scene);

}  // namespace duo::raytrace
