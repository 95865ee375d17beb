#include "common/scene/translate.h"

#include <algorithm>
#include <cmath>

namespace duo {

void translate(Scene& scene, glm::dvec3 offset) {
  const auto move = [&](glm::vec3& p) { p = glm::vec3(glm::dvec3(p) + offset); };
  for (TriangleMesh& mesh : scene.meshes)
    for (glm::vec3& p : mesh.positions) move(p);
  for (Light& light : scene.lights) {
    if (light.type != LightType::Directional) move(light.position);
    if (light.type == LightType::Area)
      for (glm::vec3& c : light.corners) move(c);
  }
  move(scene.camera.position);
  move(scene.camera.look_at);
  if (scene.bake_pose) {  // shared with other copies: moved in a copy of its own
    Scene pose = *scene.bake_pose;
    translate(pose, offset);
    scene.bake_pose = std::make_shared<const Scene>(std::move(pose));
  }
}

glm::dvec3 camera_frame_origin(const Scene& scene) {
  const Bounds3 bounds = scene.bounds();
  if (bounds.empty()) return glm::dvec3(0.0);
  const glm::dvec3 extent(bounds.extent());
  const glm::dvec3 reach = glm::abs(glm::dvec3(scene.camera.position) - glm::dvec3(bounds.center()));
  const double size = std::max({extent.x, extent.y, extent.z, reach.x, reach.y, reach.z, 1e-30});
  const double grid = std::exp2(std::ceil(std::log2(size)) + 1.0);
  // A non-finite vertex or camera: no move, so that validation reports the
  // input as it was given rather than a scene of NaNs.
  const glm::vec3 camera = scene.camera.position;
  if (!std::isfinite(grid) || !std::isfinite(camera.x) || !std::isfinite(camera.y) || !std::isfinite(camera.z))
    return glm::dvec3(0.0);
  return grid * glm::round(glm::dvec3(scene.camera.position) / grid);
}

CameraRelativeScene::CameraRelativeScene(const Scene& world, bool enabled) : world_(world) {
  if (enabled) origin_ = camera_frame_origin(world);
  if (origin_ == glm::dvec3(0.0)) return;
  moved_ = world;
  translate(*moved_, -origin_);
}

}  // namespace duo
