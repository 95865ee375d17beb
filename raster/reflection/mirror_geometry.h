#pragma once
// The scene's mirrors as the reflection techniques see them: every mesh with
// a mirror material, its probe position (bounding-box centre) and, when all
// its vertices lie on one plane, that plane (planar mirrors).
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/scene/scene.h"

namespace duo::raster {

struct Mirror {
  std::uint32_t object_id = 0;
  std::string name;
  glm::vec3 reflectance{0.0f};
  glm::vec3 centre{0.0f};  // bounding-box centre, world units
  bool planar = false;     // every vertex within 1e-4 × the scene's diagonal of `plane`
  glm::vec4 plane{0.0f};   // planar: (n, d), n unit, n·p + d = 0 on the mirror
};

std::vector<Mirror> scene_mirrors(const Scene& scene);

// The affine reflection about plane (n, d), n unit: p ↦ p − 2(n·p + d)n.
glm::mat4 mirror_matrix(glm::vec4 plane);

}  // namespace duo::raster
