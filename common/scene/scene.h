#pragma once
// The flattened scene both backends consume: one camera, lights, materials, and
// every shape turned into world-space triangles with an object id.
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/scene/camera.h"
#include "common/scene/light.h"
#include "common/scene/material.h"
#include "common/scene/mesh.h"

namespace duo {

struct Environment {
  glm::vec3 radiance{0.0f};  // constant radiance from every direction, W/(m²·sr), RGB
};

struct Scene {
  std::filesystem::path source;  // the scene file, for messages
  Camera camera;
  std::vector<Light> lights;
  std::vector<Material> materials;
  std::vector<TriangleMesh> meshes;  // meshes[i].object_id == i + 1
  Environment environment;

  Bounds3 bounds() const {
    Bounds3 b;
    for (const TriangleMesh& m : meshes) b.extend(m.bounds());
    return b;
  }
  std::size_t triangle_count() const {
    std::size_t n = 0;
    for (const TriangleMesh& m : meshes) n += m.triangles.size();
    return n;
  }
};

}  // namespace duo
