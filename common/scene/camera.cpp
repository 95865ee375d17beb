#include "common/scene/camera.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace duo {

CameraFrame camera_frame(const Camera& camera) {
  glm::vec3 forward = glm::normalize(camera.look_at - camera.position);
  glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
  return {forward, right, glm::cross(right, forward)};
}

PrimaryRays::PrimaryRays(const Camera& camera) {
  const CameraFrame frame = camera_frame(camera);
  const float scale_y = std::tan(glm::radians(camera.vfov_deg) * 0.5f), scale_x = scale_y * camera.aspect();
  corner_ = frame.forward - scale_x * frame.right + scale_y * frame.up;
  step_x_ = (2.0f * scale_x / float(camera.width)) * frame.right;
  step_y_ = (-2.0f * scale_y / float(camera.height)) * frame.up;
}

glm::mat4 view_matrix(const Camera& camera) {
  return glm::lookAt(camera.position, camera.look_at, camera_frame(camera).up);
}

glm::mat4 projection_matrix(const Camera& camera, float near, float far) {
  return glm::perspective(glm::radians(camera.vfov_deg), camera.aspect(), near, far);
}

}  // namespace duo
