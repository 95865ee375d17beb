#include "common/scene/camera.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace duo {

CameraFrame camera_frame(const Camera& camera) {
  glm::vec3 forward = glm::normalize(camera.look_at - camera.position);
  glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
  return {forward, right, glm::cross(right, forward)};
}

PrimaryRays::PrimaryRays(const Camera& camera)
    : frame_(camera_frame(camera)), width_(float(camera.width)), height_(float(camera.height)) {
  scale_y_ = std::tan(glm::radians(camera.vfov_deg) * 0.5f);
  scale_x_ = scale_y_ * camera.aspect();
}

glm::vec3 PrimaryRays::direction(float px, float py) const {
  const float ndc_x = 2.0f * px / width_ - 1.0f;
  const float ndc_y = 1.0f - 2.0f * py / height_;
  return glm::normalize(frame_.forward + (ndc_x * scale_x_) * frame_.right + (ndc_y * scale_y_) * frame_.up);
}

glm::mat4 view_matrix(const Camera& camera) {
  return glm::lookAt(camera.position, camera.look_at, camera_frame(camera).up);
}

glm::mat4 projection_matrix(const Camera& camera, float near, float far) {
  return glm::perspective(glm::radians(camera.vfov_deg), camera.aspect(), near, far);
}

}  // namespace duo
