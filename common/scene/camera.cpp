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

std::optional<glm::vec2> film_position(const Camera& camera, glm::vec3 p) {
  const CameraFrame frame = camera_frame(camera);
  const glm::vec3 d = p - camera.position;
  const float z = glm::dot(d, frame.forward);
  if (!(z > 0.0f)) return std::nullopt;
  const float scale_y = std::tan(glm::radians(camera.vfov_deg) * 0.5f), scale_x = scale_y * camera.aspect();
  const float u = glm::dot(d, frame.right) / z, v = glm::dot(d, frame.up) / z;  // the film plane at distance 1
  return glm::vec2((u + scale_x) * float(camera.width) / (2.0f * scale_x), (scale_y - v) * float(camera.height) / (2.0f * scale_y));
}

glm::mat4 view_matrix(const Camera& camera) {
  return glm::lookAt(camera.position, camera.look_at, camera_frame(camera).up);
}

glm::mat4 projection_matrix(const Camera& camera, float near, float far) {
  return glm::perspective(glm::radians(camera.vfov_deg), camera.aspect(), near, far);
}

}  // namespace duo
