#include "common/scene/translate.h"

namespace duo {

void translate(Scene& scene, glm::dvec3 offset) {
  const auto move = [&](glm::vec3& p) { p = glm::vec3(glm::dvec3(p) + offset); };
  for (TriangleMesh& mesh : scene.meshes)
    for (glm::vec3& p : mesh.positions) move(p);
  for (Light& light : scene.lights) {
    if (light.type == LightType::Spot || light.type == LightType::Point) move(light.position);
    if (light.type == LightType::Area)
      for (glm::vec3& c : light.corners) move(c);
  }
  move(scene.camera.position);
  move(scene.camera.look_at);
}

}  // namespace duo
