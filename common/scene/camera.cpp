#include "common/scene/camera.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace duo {

CameraFrame camera_frame(const Camera& camera) {
  glm::vec3 forward = glm::normalize(camera.look_at - camera.position);
  glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
  return {forward, right, glm::cross(right, forward)};
}

glm::vec3 primary_ray_direction(const Camera& camera, float px, float py) {
  const CameraFrame frame = camera_frame(camera);
  const float tan_half = std::tan(glm::radians(camera.vfov_deg) * 0.5f);
  const float ndc_x = 2.0f * px / float(camera.width) - 1.0f;
  const float ndc_y = 1.0f - 2.0f * py / float(camera.height);
  return glm::normalize(frame.forward + ndc_x * tan_half * camera.aspect() * frame.right +
                        ndc_y * tan_half * frame.up);
}

glm::mat4 view_matrix(const Camera& camera) {
  return glm::lookAt(camera.position, camera.look_at, camera_frame(camera).up);
}

glm::mat4 projection_matrix(const Camera& camera, float near, float far) {
  return glm::perspective(glm::radians(camera.vfov_deg), camera.aspect(), near, far);
}

}  // namespace duo
